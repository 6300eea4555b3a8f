hatchlight_add_gtest(test_mr_detection
  SOURCES shadow_detection_test.cpp shadow_evaluation_test.cpp mr_detect_command_test.cpp
  LIBS hl_mr hl_mr_command hatchlight::opencv_imgcodecs)
