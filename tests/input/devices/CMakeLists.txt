hatchlight_add_gtest(test_input_devices
  SOURCES
    device_config_test.cpp
    hid_inputs_test.cpp
    hid_vanish_test.cpp
    hid_matching_test.cpp
    evdev_inputs_test.cpp
    gpio_knob_inputs_test.cpp
    presence_and_long_press_test.cpp
    device_nodes_test.cpp
  LIBS hl_inputd_core
  LABELS input)
target_include_directories(test_input_devices PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/control
                           ${PROJECT_SOURCE_DIR}/tests/input/hid)
