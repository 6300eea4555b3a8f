hatchlight_add_gtest(test_scene_file SOURCES scene_file_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_scene_totals SOURCES scene_totals_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_light_frustum_fit SOURCES light_frustum_fit_test.cpp LIBS hl_frame)
hatchlight_add_gtest(test_frame_logic SOURCES frame_logic_test.cpp LIBS hl_frame)
hatchlight_add_gtest(test_projector SOURCES projector_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_billboard SOURCES billboard_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_spherical_harmonics SOURCES spherical_harmonics_test.cpp LIBS hl_scene)
hatchlight_add_gtest(test_environment_probe SOURCES environment_probe_test.cpp
                     LIBS hl_scene hl_image PNG::PNG)
