# Pure frame logic (no GL): screen-space bounds for scissoring full-screen passes.
hatchlight_add_gtest(test_screen_bounds SOURCES screen_bounds_test.cpp LIBS hl_view)
