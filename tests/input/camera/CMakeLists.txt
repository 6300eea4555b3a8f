hatchlight_add_gtest(test_camera
  SOURCES
    camera_geometry_test.cpp
    flashlight_tracker_test.cpp
    camera_config_test.cpp
    frame_sources_test.cpp
    plane_rows_test.cpp
    bad_frame_run_test.cpp
  LIBS hl_camera hatchlight::opencv_imgcodecs
  LABELS input)

hatchlight_add_gtest(test_camera_input
  SOURCES camera_input_test.cpp
  LIBS hl_inputd_core
  LABELS input)

# The camera plugin loader against modules built here: the fake plugin (plain C, synthetic
# frames), the same claiming ABI 99, without its entry, linking a library that is not found
# at load time (as a plugin whose libcamera the board lacks), and with the first version-1
# table (no open_file); the real libcamera plugin where it is built, and the file plugin.
foreach(variant "" "_other_abi" "_no_entry" "_missing_library" "_first_table")
  set(module fake_camera_plugin${variant})
  add_library(${module} MODULE fake_camera_plugin.c)
  set_target_properties(${module} PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden)
  target_include_directories(${module} PRIVATE ${CMAKE_BINARY_DIR}/layers/hl_frame_sources)
endforeach()
target_compile_definitions(fake_camera_plugin_other_abi PRIVATE FAKE_ABI_VERSION=99)
target_compile_definitions(fake_camera_plugin_no_entry PRIVATE FAKE_NO_ENTRY)
target_compile_definitions(fake_camera_plugin_first_table PRIVATE
                           FAKE_STRUCT_SIZE=HL_CAMERA_PLUGIN_MIN_STRUCT_SIZE)
add_library(fake_camera_dependency SHARED fake_camera_dependency.c)
set_target_properties(fake_camera_dependency PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/not-on-the-load-path)
target_link_libraries(fake_camera_plugin_missing_library PRIVATE fake_camera_dependency)
target_link_options(fake_camera_plugin_missing_library PRIVATE -Wl,--no-as-needed)
set_target_properties(fake_camera_plugin_missing_library PROPERTIES SKIP_BUILD_RPATH ON)
hatchlight_add_gtest(test_camera_plugin
  SOURCES camera_plugin_test.cpp
  LIBS hl_camera ${CMAKE_DL_LIBS}
  LABELS input)
add_dependencies(test_camera_plugin fake_camera_plugin fake_camera_plugin_other_abi
                 fake_camera_plugin_no_entry fake_camera_plugin_missing_library
                 fake_camera_plugin_first_table)
target_compile_definitions(test_camera_plugin PRIVATE
  FAKE_CAMERA_PLUGIN="$<TARGET_FILE:fake_camera_plugin>"
  FAKE_CAMERA_PLUGIN_OTHER_ABI="$<TARGET_FILE:fake_camera_plugin_other_abi>"
  FAKE_CAMERA_PLUGIN_NO_ENTRY="$<TARGET_FILE:fake_camera_plugin_no_entry>"
  FAKE_CAMERA_PLUGIN_MISSING_LIBRARY="$<TARGET_FILE:fake_camera_plugin_missing_library>"
  FAKE_CAMERA_PLUGIN_FIRST_TABLE="$<TARGET_FILE:fake_camera_plugin_first_table>"
  HATCHLIGHT_CAMERA_PLUGIN_DIR="${HATCHLIGHT_CAMERA_PLUGIN_DIR}")
if(TARGET hatchlight-camera-libcamera)
  add_dependencies(test_camera_plugin hatchlight-camera-libcamera)
  target_compile_definitions(test_camera_plugin PRIVATE
    LIBCAMERA_CAMERA_PLUGIN="$<TARGET_FILE:hatchlight-camera-libcamera>")
endif()

# Neither program links libcamera (only its plugin does), nor OpenCV's videoio or imgcodecs
# (only the file camera plugin and the image codecs module do): readelf -d lists none of them
# NEEDED.
add_test(NAME programs_link_no_module_libraries
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/module_libraries_not_needed_test.sh
                 $<TARGET_FILE:hatchlight> $<TARGET_FILE:hatchlight-inputd>)
set_tests_properties(programs_link_no_module_libraries PROPERTIES LABELS input)
