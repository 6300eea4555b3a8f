find_package(GTest REQUIRED)
include(GoogleTest)

# The modules the programs dlopen (the file camera plugin, the image codecs), as this build made
# them: the programs look in the installed HATCHLIGHT_CAMERA_PLUGIN_DIR unless the environment
# names a module, so every test names this build's. Script tests (add_test) get it as their
# ENVIRONMENT (hatchlight_tests_use_built_modules() at the end of their folder's list);
# GoogleTest executables set it in-process before main() (tests/build_tree_modules.cpp, in
# hl_test_build_tree_modules), since gtest_discover_tests' PROPERTIES cannot carry a list.
set(HATCHLIGHT_TEST_MODULE_ENVIRONMENT "")
if(TARGET hatchlight-camera-file)
  list(APPEND HATCHLIGHT_TEST_MODULE_ENVIRONMENT
       "HATCHLIGHT_CAMERA_FILE_PLUGIN=$<TARGET_FILE:hatchlight-camera-file>")
endif()
if(TARGET hatchlight-image-codecs)
  list(APPEND HATCHLIGHT_TEST_MODULE_ENVIRONMENT
       "HATCHLIGHT_IMAGE_CODECS_MODULE=$<TARGET_FILE:hatchlight-image-codecs>")
endif()

function(hatchlight_tests_use_built_modules)
  get_property(tests DIRECTORY PROPERTY TESTS)
  if(tests AND HATCHLIGHT_TEST_MODULE_ENVIRONMENT)
    set_property(TEST ${tests} APPEND PROPERTY ENVIRONMENT ${HATCHLIGHT_TEST_MODULE_ENVIRONMENT})
  endif()
endfunction()

# hatchlight_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l1 l2])
function(hatchlight_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} hl_test_build_tree_modules GTest::gtest
                                        GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HATCHLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HATCHLIGHT_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HATCHLIGHT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  set(labels unit)
  if(ARG_LABELS)
    set(labels ${ARG_LABELS})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()
