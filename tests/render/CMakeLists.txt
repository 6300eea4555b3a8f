# Headless render tests on Mesa llvmpipe (EGL surfaceless); each runs twice: as the driver
# comes, and held to GLES 3.0 with MESA_GLES_VERSION_OVERRIDE=3.0.
add_library(hl_render_test_support STATIC render_test_support.cpp)
target_link_libraries(hl_render_test_support PUBLIC hl_kiosk)
target_include_directories(hl_render_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

function(hatchlight_add_render_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hl_render_test_support hl_test_build_tree_modules
                                        GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HATCHLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  add_test(NAME ${name}_gles30 COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS render)
  set_tests_properties(${name}_gles30 PROPERTIES LABELS render
                       ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=3.0")
endfunction()

hatchlight_add_render_test(test_default_exhibit default_exhibit_test.cpp)
hatchlight_add_render_test(test_volume_shadows volume_shadows_test.cpp analytic_shadows.cpp)
hatchlight_add_render_test(test_planar_shadows planar_shadows_test.cpp analytic_shadows.cpp)
hatchlight_add_render_test(test_soft_shadows soft_shadows_test.cpp)
target_link_libraries(test_soft_shadows PRIVATE hl_reference)
hatchlight_add_render_test(test_technique_fallback technique_fallback_test.cpp)
hatchlight_add_render_test(test_scene_load scene_load_test.cpp)
hatchlight_add_render_test(test_light_types light_types_test.cpp)
target_link_libraries(test_light_types PRIVATE hl_reference)
if(HATCHLIGHT_HAVE_MR)
  hatchlight_add_render_test(test_mixed_reality mixed_reality_test.cpp)
  target_link_libraries(test_mixed_reality PRIVATE hl_mr_plate hl_reference hatchlight::opencv_imgcodecs)
endif()
hatchlight_add_render_test(test_hard_cases hard_cases_test.cpp hard_model_files.cpp)
# The model hard cases write their scan (and a copy of its scene) into this build folder and
# read the teapot from ../shared/data.
target_compile_definitions(test_hard_cases PRIVATE
                           HATCHLIGHT_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
                           HATCHLIGHT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
hatchlight_add_render_test(test_reflection reflection_test.cpp)
target_link_libraries(test_reflection PRIVATE hl_reference)
target_link_libraries(test_hard_cases PRIVATE hl_reference hl_bench)
# The pen-and-ink look (issue 3): styles, outlines, temporal coherence, penumbrae; 320x180.
hatchlight_add_render_test(test_look look_test_support.cpp style_switch_test.cpp outline_test.cpp
                           temporal_coherence_test.cpp penumbra_test.cpp glow_test.cpp
                           ink_cache_test.cpp)
target_link_libraries(test_look PRIVATE hl_style)
# Issue 14: long strokes, no visible tile period; a flat plane at 640x360.
hatchlight_add_render_test(test_stroke_texture look_test_support.cpp ink_statistics.cpp
                           stroke_texture_test.cpp)
hatchlight_add_render_test(test_projector_render look_test_support.cpp projector_test.cpp)
hatchlight_add_render_test(test_billboard_render look_test_support.cpp billboard_test.cpp)
if(TARGET hl_tone_reproduction)
  hatchlight_add_render_test(test_tone_reproduction tone_reproduction_test.cpp)
  target_link_libraries(test_tone_reproduction PRIVATE hl_tone_reproduction)
endif()
if(TARGET hl_tone_reproduction AND HATCHLIGHT_HAVE_OPENCV_IMGCODECS)
  hatchlight_add_render_test(test_golden_look look_test_support.cpp golden_look_test.cpp)
  target_link_libraries(test_golden_look PRIVATE hl_tone_reproduction hatchlight::opencv_imgcodecs
                        hatchlight::opencv_core)
endif()
# Rotation and mirror (render --rotation, --mirror): pixel-exact against unturned renders.
hatchlight_add_render_test(test_display_transform display_transform_test.cpp)
# The environment probes of the shipped scenes (config/probes/), made by the project.
if(HATCHLIGHT_HAVE_OPENCV_CORE AND HATCHLIGHT_HAVE_OPENCV_IMGCODECS)
  add_executable(make_probes make_probes.cpp)
  target_link_libraries(make_probes PRIVATE hl_image glm::glm hatchlight::opencv_imgcodecs
                        hatchlight::opencv_core)
endif()
hatchlight_add_render_test(test_environment_render look_test_support.cpp environment_test.cpp)
# Model files (issue 14): the shared real meshes drawn by the default technique, 320x180.
hatchlight_add_render_test(test_model_render model_render_test.cpp)
target_link_libraries(test_model_render PRIVATE hl_reference)
# A 1.6-million-triangle scan simplified to fit the totals, shadowing through its caster mesh.
# About 12 s (writing, importing and ray casting 1.6 M triangles): labelled slow, so it runs once,
# in the ordinary build (not under the sanitizers, no _gles30 twin: no GLES 3.1 path is in it).
add_executable(test_model_detail_render model_detail_render_test.cpp)
target_link_libraries(test_model_detail_render PRIVATE hl_render_test_support hl_reference
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(test_model_detail_render PRIVATE
                           HATCHLIGHT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_model_detail_render COMMAND test_model_detail_render)
set_tests_properties(test_model_detail_render PROPERTIES LABELS "render;slow")
# Pictures from PNG files (issue 14): a ring sprite's shadow against the reference, a checker gobo.
hatchlight_add_render_test(test_picture_file_render look_test_support.cpp picture_file_test.cpp)
target_link_libraries(test_picture_file_render PRIVATE hl_reference hl_image)
# Hatching that follows a model's form (issue 14): tone, temporal coherence and stroke direction
# on each shared real mesh, 320x180.
if(TARGET hl_tone_reproduction)
  hatchlight_add_render_test(test_model_hatching look_test_support.cpp model_hatching_test.cpp)
  target_link_libraries(test_model_hatching PRIVATE hl_tone_reproduction hl_reference)
endif()

# Label asan-render: the render tests .ci/run repeats under ASan + UBSan (the reasons are there).
set(asan_render_tests test_scene_load test_default_exhibit test_model_render test_hard_cases
                      test_reflection test_display_transform test_golden_look test_mixed_reality)
get_property(render_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
foreach(target IN LISTS render_targets)
  get_target_property(type ${target} TYPE)
  if(NOT type STREQUAL "EXECUTABLE" OR NOT target MATCHES "^test_")
    continue()
  endif()
  if(target IN_LIST asan_render_tests)
    set_property(TEST ${target} APPEND PROPERTY LABELS asan-render)
  elseif(HATCHLIGHT_SANITIZED_TEST_SUBSET)
    # The sanitizer build (preset asan) runs only the asan-render tests of this folder, so it
    # builds only those: the others' executables were about a third of its build time.
    set_target_properties(${target} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  endif()
endforeach()
