hatchlight_add_gtest(test_gpio_input
  SOURCES
    encoder_trace_generator.cpp
    quadrature_decoder_test.cpp
    generated_traces_test.cpp
    edge_reorder_buffer_test.cpp
    rotary_acceleration_test.cpp
    button_debouncer_test.cpp
    gpio_trace_test.cpp
    replay_gpio_command_test.cpp
  LIBS hl_gpio
  LABELS input)

if(HATCHLIGHT_HAVE_GPIOD)
  hatchlight_add_gtest(test_gpiod_encoder_lines
    SOURCES gpiod_encoder_lines_test.cpp
    LIBS hl_gpio
    LABELS input device)
endif()
