# Soak: 20,000 headless frames with random control churn (label slow, run by CI).
add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE hl_render_test_support GTest::gtest GTest::gtest_main)
add_test(NAME soak_render_churn COMMAND soak_test)
set_tests_properties(soak_render_churn PROPERTIES LABELS "slow;render" TIMEOUT 1200)
