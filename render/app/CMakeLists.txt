# The hatchlight executable's subcommands: run, render, reference, export, bench, prepare, ctl,
# mr-detect.

# `hatchlight ctl` and `hatchlight ctl room`.
add_library(hl_ctl STATIC ctl_command.cpp ctl_room_command.cpp status_json.cpp)
hatchlight_layer(hl_ctl)
target_link_libraries(hl_ctl PUBLIC hl_transport hl_room hl_room_link hl_toml CLI11::CLI11
                      PRIVATE nlohmann_json::nlohmann_json)

# `hatchlight reference` and `hatchlight export`.
add_library(hl_reference_command STATIC reference_command.cpp export_command.cpp)
hatchlight_layer(hl_reference_command)
target_link_libraries(hl_reference_command PUBLIC CLI11::CLI11 hl_scene_view_cli hl_reference hl_image
                      hl_scene PRIVATE spdlog::spdlog)

# `--rotation` and `--mirror` of `render` and `run`.
add_library(hl_display_options STATIC display_options.cpp)
hatchlight_layer(hl_display_options)
target_link_libraries(hl_display_options PUBLIC CLI11::CLI11 hl_display_logic PRIVATE spdlog::spdlog)

add_executable(hatchlight main.cpp render_command.cpp run_command.cpp bench_command.cpp
                          prepare_command.cpp import_model_command.cpp)
target_link_libraries(hatchlight PRIVATE hl_kiosk hl_display_options hl_ctl hl_reference_command
                      hl_scene_view_cli hl_bench hl_logging hl_build_version CLI11::CLI11)
# build/render/hatchlight, where deploy/demo.sh and the README's commands find it.
set_target_properties(hatchlight PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/render)
if(HATCHLIGHT_HAVE_MR)
  target_compile_definitions(hatchlight PRIVATE HATCHLIGHT_HAVE_MR)
  target_link_libraries(hatchlight PRIVATE hl_mr_command)
endif()
