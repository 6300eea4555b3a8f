hatchlight_add_gtest(test_mr_detection
  SOURCES test_shadow_detection.cpp test_shadow_evaluation.cpp test_mr_detect_command.cpp
  LIBS hl_mr hl_mr_command hatchlight::opencv_imgcodecs)
