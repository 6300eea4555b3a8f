# This build's modules for every GoogleTest executable (cmake/HatchlightTesting.cmake).
add_library(hl_test_build_tree_modules OBJECT build_tree_modules.cpp)
if(TARGET hatchlight-camera-file)
  add_dependencies(hl_test_build_tree_modules hatchlight-camera-file)
  target_compile_definitions(hl_test_build_tree_modules PRIVATE
    BUILT_CAMERA_FILE_PLUGIN="$<TARGET_FILE:hatchlight-camera-file>")
endif()
if(TARGET hatchlight-image-codecs)
  add_dependencies(hl_test_build_tree_modules hatchlight-image-codecs)
  target_compile_definitions(hl_test_build_tree_modules PRIVATE
    BUILT_IMAGE_CODECS_MODULE="$<TARGET_FILE:hatchlight-image-codecs>")
endif()

add_subdirectory(unit)
add_subdirectory(input)
add_subdirectory(render)
add_subdirectory(e2e)
add_subdirectory(soak)
add_subdirectory(install)
add_subdirectory(faults)
add_subdirectory(room)
add_subdirectory(fuzz)
add_subdirectory(bench)
add_subdirectory(cross)
