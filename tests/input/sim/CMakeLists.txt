hatchlight_add_gtest(input_sim_timeline_test SOURCES timeline_test.cpp LIBS hl_sim LABELS input)
hatchlight_add_gtest(input_sim_inputd_test SOURCES inputd_sim_test.cpp inputd_device_reasons_test.cpp
                     update_coalescer_test.cpp
                     LIBS hl_inputd_core LABELS input)
# Shares the temp-dir and serve-loop helpers of the control tests.
target_include_directories(input_sim_inputd_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/control)
hatchlight_add_gtest(input_sim_latency_test SOURCES inputd_latency_test.cpp LIBS hl_inputd_core LABELS input)
target_include_directories(input_sim_latency_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/control)
