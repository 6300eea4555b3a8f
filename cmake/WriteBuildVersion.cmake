# Script mode (cmake -P), run at every build by the hl_build_version_info target: writes OUT, a
# header holding the git description of the source when it is a checkout (empty otherwise), only
# when its content changes, so a new commit recompiles one file.
# Inputs: -DSOURCE_DIR= -DOUT=
set(description "")
if(EXISTS "${SOURCE_DIR}/.git")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND "${GIT_EXECUTABLE}" describe --tags --always --dirty
                    WORKING_DIRECTORY "${SOURCE_DIR}" RESULT_VARIABLE git_result
                    OUTPUT_VARIABLE git_description OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(git_result EQUAL 0)
      set(description "${git_description}")
    endif()
  endif()
endif()
set(content "#define HATCHLIGHT_GIT_DESCRIPTION \"${description}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL content)
  file(WRITE "${OUT}" "${content}")
endif()
