# The display's pure logic: connector and mode choice on recorded lists, rotation and mirror.
hatchlight_add_gtest(platform_display_choice_test SOURCES display_choice_test.cpp
                     LIBS hl_display_logic)
hatchlight_add_gtest(platform_display_transform_test SOURCES display_transform_test.cpp
                     LIBS hl_display_logic)
