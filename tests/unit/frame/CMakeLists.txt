# Pure frame logic (no GL): screen-space bounds for scissoring full-screen passes.
hatchlight_add_gtest(test_screen_bounds SOURCES screen_bounds_test.cpp LIBS hl_view)

# The controls resolved into each layer's typed settings, and the one table of technique names.
hatchlight_add_gtest(test_frame_settings SOURCES frame_settings_test.cpp LIBS hl_frame)
