# The kiosk's pure pieces: attract-mode drift, the settings file (parse, reload diff), --sweep,
# opening hours and the power they give; `ctl status --json`; `--rotation` and `--mirror`.
hatchlight_add_gtest(app_attract_mode_test SOURCES attract_mode_test.cpp LIBS hl_kiosk_settings)
hatchlight_add_gtest(app_renderer_config_test SOURCES renderer_config_test.cpp LIBS hl_kiosk_settings)
hatchlight_add_gtest(app_control_sweep_test SOURCES control_sweep_test.cpp LIBS hl_kiosk_settings)
hatchlight_add_gtest(app_opening_hours_test SOURCES opening_hours_test.cpp LIBS hl_kiosk_settings)
hatchlight_add_gtest(app_power_schedule_test SOURCES power_schedule_test.cpp LIBS hl_kiosk_settings)
hatchlight_add_gtest(app_status_json_test SOURCES status_json_test.cpp LIBS hl_ctl)
hatchlight_add_gtest(app_display_options_test SOURCES display_options_test.cpp LIBS hl_display_options)
