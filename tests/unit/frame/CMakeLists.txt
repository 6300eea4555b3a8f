# Pure frame logic (no GL): screen-space bounds for scissoring full-screen passes.
hatchlight_add_gtest(test_screen_bounds SOURCES test_screen_bounds.cpp LIBS hl_scene glm::glm)
target_include_directories(test_screen_bounds PRIVATE ${PROJECT_SOURCE_DIR}/render)

# The controls resolved into each layer's typed settings, and the one table of technique names.
hatchlight_add_gtest(test_frame_settings SOURCES frame_settings_test.cpp LIBS hl_render)
