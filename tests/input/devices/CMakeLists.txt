hatchlight_add_gtest(test_input_devices
  SOURCES
    test_device_config.cpp
    test_hid_inputs.cpp
    test_hid_vanish.cpp
    test_evdev_inputs.cpp
    test_gpio_knob_inputs.cpp
    test_presence_and_long_press.cpp
    test_device_nodes.cpp
  LIBS hl_inputd_core
  LABELS input)
target_include_directories(test_input_devices PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/control)
