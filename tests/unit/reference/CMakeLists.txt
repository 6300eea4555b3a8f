hatchlight_add_gtest(test_reference_bvh SOURCES bvh_test.cpp LIBS hl_reference)
hatchlight_add_gtest(test_reference_analytic_shadows SOURCES analytic_shadow_test.cpp
                     LIBS hl_reference)
hatchlight_add_gtest(test_reference_degenerate SOURCES degenerate_triangles_test.cpp
                     LIBS hl_reference)
hatchlight_add_gtest(test_reference_commands SOURCES commands_test.cpp
                     LIBS hl_reference_command nlohmann_json::nlohmann_json)
