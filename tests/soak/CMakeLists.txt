# Soak: 20,000 headless frames with random control churn (label slow, run by CI).
add_executable(soak_test soak_test.cpp)
target_link_libraries(soak_test PRIVATE hl_render_test_support GTest::gtest GTest::gtest_main)
add_test(NAME soak_render_churn COMMAND soak_test)
# llvmpipe rasterizes on the calling thread (LP_NUM_THREADS=0): its rasterizer threads'
# memory pools wander by ±10 MB with timing, which would drown a leak; on one thread the
# settled readings agree to 0.4 MB, and the run takes as long (186 s, measured).
# COST: the longest test starts first, so a fresh build's ctest -j (no timings on record yet)
# runs the rest beside it instead of after it.
set_tests_properties(soak_render_churn PROPERTIES LABELS "slow;render" TIMEOUT 1200
                     ENVIRONMENT "LP_NUM_THREADS=0" COST 1000)

# The programs load this build's modules (cmake/HatchlightTesting.cmake).
hatchlight_tests_use_built_modules()
