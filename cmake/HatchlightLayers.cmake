# One library per folder, and the folder's headers visible only to what links it.
#
# hatchlight_layer(TARGET) gives TARGET a PUBLIC include directory that holds its own folder's
# headers and nothing else: build/layers/TARGET/<folder>/x.h, a link to the source folder's x.h,
# where <folder> is the folder's path under render/ or firmware-host/ ("gl", "control/transport").
# Sources keep writing #include "gl/program.h"; the header is found only when the including
# target links hl_gl, directly or through a PUBLIC dependency. So an include that breaks a
# layer rule of docs/architecture.md fails to build, instead of being held by convention.
function(hatchlight_layer target)
  set(source_dir ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(root render firmware-host)
    file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/${root} ${source_dir})
    if(NOT folder MATCHES "^\\.\\.")
      break()
    endif()
  endforeach()
  set(layer_dir ${CMAKE_BINARY_DIR}/layers/${target})
  file(REMOVE_RECURSE ${layer_dir})
  file(MAKE_DIRECTORY ${layer_dir}/${folder})
  file(GLOB headers CONFIGURE_DEPENDS ${source_dir}/*.h)
  foreach(header IN LISTS headers)
    get_filename_component(name ${header} NAME)
    file(CREATE_LINK ${header} ${layer_dir}/${folder}/${name} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC ${layer_dir})
endfunction()
