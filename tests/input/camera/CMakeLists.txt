hatchlight_add_gtest(test_camera
  SOURCES
    camera_geometry_test.cpp
    flashlight_tracker_test.cpp
    camera_config_test.cpp
    frame_sources_test.cpp
    plane_copy_test.cpp
    bad_frame_run_test.cpp
  LIBS hl_camera hatchlight::opencv_imgcodecs
  LABELS input)

hatchlight_add_gtest(test_camera_input
  SOURCES camera_input_test.cpp
  LIBS hl_inputd_core
  LABELS input)
