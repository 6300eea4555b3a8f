# hl_inputd_core: the daemon's event loop and `run` command. hatchlight-inputd: the executable,
# with the gpio/hid subcommands when those libraries are part of the build.
add_library(hl_inputd_core input_daemon.cpp run_command.cpp)
target_include_directories(hl_inputd_core PUBLIC ${PROJECT_SOURCE_DIR}/firmware-host)
target_link_libraries(hl_inputd_core PUBLIC hl_control hl_mapping hl_sim CLI11::CLI11 spdlog::spdlog)

add_executable(hatchlight-inputd main.cpp)
target_link_libraries(hatchlight-inputd PRIVATE hl_inputd_core)
if(TARGET hl_gpio)
  target_link_libraries(hatchlight-inputd PRIVATE hl_gpio)
  target_compile_definitions(hatchlight-inputd PRIVATE HATCHLIGHT_HAVE_GPIO_COMMANDS)
endif()
if(TARGET hl_hid)
  target_link_libraries(hatchlight-inputd PRIVATE hl_hid)
  target_compile_definitions(hatchlight-inputd PRIVATE HATCHLIGHT_HAVE_HID_COMMANDS)
endif()
install(TARGETS hatchlight-inputd RUNTIME DESTINATION bin)
