hatchlight_add_gtest(test_scene_file SOURCES scene_file_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_mirror_planes SOURCES mirror_planes_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_scene_totals SOURCES scene_totals_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_light_frustum_fit SOURCES light_frustum_fit_test.cpp LIBS hl_frame)
hatchlight_add_gtest(test_frame_logic SOURCES frame_logic_test.cpp LIBS hl_frame)
hatchlight_add_gtest(test_projector SOURCES projector_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_billboard SOURCES billboard_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_spherical_harmonics SOURCES spherical_harmonics_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_environment_probe SOURCES environment_probe_test.cpp
                     LIBS hl_scene hl_image PNG::PNG)
hatchlight_add_gtest(test_model_import SOURCES model_import_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_mesh_repair SOURCES mesh_repair_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_model_scene SOURCES model_scene_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_model_cache SOURCES model_cache_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_model_detail SOURCES model_detail_test.cpp LIBS hl_scene)
# The isolated import: the real `hatchlight import-model`, and a child that misbehaves.
hatchlight_add_gtest(test_model_import_isolation SOURCES model_import_isolation_test.cpp
                     LIBS hl_scene hl_util)
target_compile_definitions(test_model_import_isolation PRIVATE
  HATCHLIGHT_BINARY="$<TARGET_FILE:hatchlight>"
  CHILD_PROCESS_HELPER="$<TARGET_FILE:child_process_helper>")
add_dependencies(test_model_import_isolation hatchlight child_process_helper)
hatchlight_add_gtest(test_picture_file SOURCES picture_file_test.cpp LIBS hl_scene hl_image)
# Hatching that follows the form (issue 14): curvature on analytic surfaces, charts.
hatchlight_add_gtest(test_mesh_curvature SOURCES mesh_curvature_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_model_hatch_coordinates SOURCES model_hatch_coordinates_test.cpp
                     LIBS hl_scene)
