hatchlight_add_gtest(test_gpio_input
  SOURCES
    encoder_trace_generator.cpp
    test_quadrature_decoder.cpp
    test_generated_traces.cpp
    test_edge_reorder_buffer.cpp
    test_rotary_acceleration.cpp
    test_button_debouncer.cpp
    test_gpio_trace.cpp
    test_replay_gpio_command.cpp
  LIBS hl_gpio
  LABELS input)

if(HATCHLIGHT_HAVE_GPIOD)
  hatchlight_add_gtest(test_gpiod_encoder_lines
    SOURCES test_gpiod_encoder_lines.cpp
    LIBS hl_gpio
    LABELS input device)
endif()
