# Fuzz targets: fuzz_<name>.cpp defines LLVMFuzzerTestOneInput; <name>/ holds its corpus
# (seeds we wrote, plus every crash input found, kept as a regression). In every build a test
# fuzz_corpus_<name> replays that corpus; with HATCHLIGHT_FUZZ=ON (clang, deploy/fuzz.sh) each
# target is also a libFuzzer binary fuzz_<name>.
option(HATCHLIGHT_FUZZ "Build libFuzzer targets (clang, -fsanitize=fuzzer)" OFF)

set(hatchlight_fuzz_targets
    protocol:hl_control scene:hl_scene hid_descriptor:hl_hid hid_recording:hl_hid
    gpio_trace:hl_gpio timeline:hl_sim mapping:hl_mapping room_payload:hl_room model:hl_scene)
if(HATCHLIGHT_HAVE_CAMERA)
  list(APPEND hatchlight_fuzz_targets camera_config:hl_camera camera_frame:hl_camera)
endif()
if(HATCHLIGHT_HAVE_LIBLO)
  list(APPEND hatchlight_fuzz_targets osc_message:hl_osc)
endif()

foreach(entry IN LISTS hatchlight_fuzz_targets)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 lib)
  add_executable(fuzz_corpus_${name} fuzz_${name}.cpp replay_test.cpp)
  target_link_libraries(fuzz_corpus_${name} PRIVATE ${lib} GTest::gtest GTest::gtest_main)
  target_compile_definitions(fuzz_corpus_${name} PRIVATE
                             HATCHLIGHT_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/${name}")
  add_test(NAME fuzz_corpus_${name} COMMAND fuzz_corpus_${name})
  set_tests_properties(fuzz_corpus_${name} PROPERTIES LABELS "unit;fuzz")
  if(HATCHLIGHT_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE ${lib})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
