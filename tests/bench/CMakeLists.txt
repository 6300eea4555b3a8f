# Benchmarks (Google Benchmark): timing lives here, never in tests. Not run by ctest.
if(HATCHLIGHT_HAVE_BENCHMARK AND HATCHLIGHT_HAVE_CAMERA AND HATCHLIGHT_HAVE_MR)
  add_executable(camera_mr_bench camera_mr_bench.cpp)
  target_link_libraries(camera_mr_bench PRIVATE hl_camera hl_mr hl_mr_plate hatchlight::opencv_imgcodecs benchmark::benchmark)
  target_compile_definitions(camera_mr_bench PRIVATE HATCHLIGHT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endif()

# Model import and preparation per 10^5 triangles (issue 14).
if(HATCHLIGHT_HAVE_BENCHMARK)
  add_executable(model_preparation_bench model_preparation_bench.cpp)
  target_link_libraries(model_preparation_bench PRIVATE hl_scene benchmark::benchmark GTest::gtest)
  target_compile_definitions(model_preparation_bench PRIVATE
                             HATCHLIGHT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data"
                             HATCHLIGHT_BINARY="$<TARGET_FILE:hatchlight>")
  add_dependencies(model_preparation_bench hatchlight)
endif()

# `hatchlight bench` at 96x54 (outputs well-formed and consistent) and technique=auto choosing
# from the table it measured. A test, not a benchmark: it asserts no timings.
# One ctest for the whole executable: the bench runs once, in SetUpTestSuite.
add_executable(test_bench_command bench_command_test.cpp)
target_link_libraries(test_bench_command PRIVATE hl_bench nlohmann_json::nlohmann_json
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(test_bench_command PRIVATE HATCHLIGHT_BINARY="$<TARGET_FILE:hatchlight>")
add_dependencies(test_bench_command hatchlight)
add_test(NAME test_bench_command COMMAND test_bench_command)
set_tests_properties(test_bench_command PROPERTIES LABELS render)

# deploy/bench-peers.sh's table (medians over rounds, glmark2's FPS in ms, ratios, budgets) on
# recorded output; runs neither program.
add_test(NAME bench_peers_table
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench_peers_table_test.sh
                 ${PROJECT_SOURCE_DIR}/deploy/bench-peers.sh)

# The programs load this build's modules (cmake/HatchlightTesting.cmake).
hatchlight_tests_use_built_modules()
