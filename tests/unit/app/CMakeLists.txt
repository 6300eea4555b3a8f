# The kiosk's pure pieces: attract-mode drift and the settings file (parse, reload diff).
hatchlight_add_gtest(app_attract_mode_test
  SOURCES attract_mode_test.cpp ${PROJECT_SOURCE_DIR}/render/app/attract_mode.cpp)
target_include_directories(app_attract_mode_test PRIVATE ${PROJECT_SOURCE_DIR}/render)

hatchlight_add_gtest(app_renderer_config_test
  SOURCES renderer_config_test.cpp ${PROJECT_SOURCE_DIR}/render/app/renderer_config.cpp
  LIBS PkgConfig::TOMLPP spdlog::spdlog hl_room)
target_include_directories(app_renderer_config_test PRIVATE ${PROJECT_SOURCE_DIR}/render)
