hatchlight_add_gtest(test_camera
  SOURCES
    test_camera_geometry.cpp
    test_flashlight_tracker.cpp
    test_camera_config.cpp
    test_frame_sources.cpp
    test_plane_copy.cpp
    test_bad_frame_run.cpp
  LIBS hl_camera hatchlight::opencv_imgcodecs
  LABELS input)

hatchlight_add_gtest(test_camera_input
  SOURCES test_camera_input.cpp
  LIBS hl_inputd_core
  LABELS input)
