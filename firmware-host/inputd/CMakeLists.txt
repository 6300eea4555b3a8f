# hl_inputd_core: the daemon's event loop, device config, device set and `run` command.
# hatchlight-inputd: the executable, with the gpio/hid subcommands.
add_library(hl_inputd_core
  input_daemon.cpp
  update_coalescer.cpp
  long_press_detector.cpp
  device_config.cpp
  device_quirks.cpp
  hid_matching.cpp
  hid_source.cpp
  evdev_source.cpp
  device_set.cpp
  room_publisher.cpp
  live_input_group.cpp
  run_command.cpp)
hatchlight_layer(hl_inputd_core)
target_link_libraries(hl_inputd_core
  PUBLIC hl_control hl_transport hl_room hl_room_link hl_mapping hl_sim hl_gpio hl_hid hl_evdev hl_hotplug hl_osc CLI11::CLI11
         spdlog::spdlog
  PRIVATE hl_toml hl_service_notifier)
if(HATCHLIGHT_HAVE_GPIOD)
  target_sources(hl_inputd_core PRIVATE gpio_knob_source.cpp)
endif()

if(HATCHLIGHT_HAVE_LIBLO)
  target_sources(hl_inputd_core PRIVATE osc_control.cpp)
endif()

if(HATCHLIGHT_HAVE_CAMERA)
  target_sources(hl_inputd_core PRIVATE camera_input.cpp)
  target_link_libraries(hl_inputd_core PUBLIC hl_camera)
  target_compile_definitions(hl_inputd_core PUBLIC HATCHLIGHT_HAVE_CAMERA=1)
endif()

add_executable(hatchlight-inputd main.cpp)
target_link_libraries(hatchlight-inputd PRIVATE hl_inputd_core hl_gpio hl_hid hl_logging hl_build_version)
