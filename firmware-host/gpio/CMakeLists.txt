# Rotary encoder input: pure decoders and trace replay always; the libgpiod backend only
# where libgpiod was found.
add_library(hl_gpio STATIC
  quadrature_decoder.cpp
  edge_reorder_buffer.cpp
  rotary_encoder.cpp
  rotary_acceleration.cpp
  button_debouncer.cpp
  gpio_trace.cpp
  gpio_knob_inputs.cpp
  replay_gpio_command.cpp)
hatchlight_layer(hl_gpio)
target_link_libraries(hl_gpio PUBLIC hl_mapping CLI11::CLI11)

if(HATCHLIGHT_HAVE_GPIOD)
  target_sources(hl_gpio PRIVATE gpiod_encoder_lines.cpp)
  target_link_libraries(hl_gpio PRIVATE PkgConfig::GPIOD)
  target_compile_definitions(hl_gpio PUBLIC HATCHLIGHT_HAVE_GPIOD=1)
endif()
