# Benchmarks (Google Benchmark): timing lives here, never in tests. Not run by ctest.
if(HATCHLIGHT_HAVE_BENCHMARK AND HATCHLIGHT_HAVE_CAMERA AND HATCHLIGHT_HAVE_MR)
  add_executable(camera_mr_bench camera_mr_bench.cpp)
  target_link_libraries(camera_mr_bench PRIVATE hl_camera hl_mr hl_mr_plate hatchlight::opencv_imgcodecs benchmark::benchmark)
  target_compile_definitions(camera_mr_bench PRIVATE HATCHLIGHT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
endif()
