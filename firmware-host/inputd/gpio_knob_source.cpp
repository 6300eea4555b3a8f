#include "inputd/gpio_knob_source.h"

#include <stdexcept>

namespace hatchlight::inputd {

gpio::GpioKnobSetup gpio_knob_setup(const GpioKnobDevice& device) {
  gpio::GpioKnobSetup setup{.turn_input = device.name, .button_input = device.button_input};
  setup.encoder.quadrature.transitions_per_detent = device.steps_per_detent;
  if (device.acceleration) setup.acceleration = gpio::AccelerationConfig{};
  return setup;
}

GpioKnobSource::GpioKnobSource(const GpioKnobDevice& device)
    : chip_(device.pins.chip),
      lines_(device.pins),
      inputs_(gpio_knob_setup(device), lines_.levels_at_start()) {}

std::vector<mapping::TimedInput> GpioKnobSource::on_readable(std::int64_t now_ns) {
  try {
    std::vector<mapping::TimedInput> out = inputs_.on_edges(lines_.wait_for_edges(0));
    for (mapping::TimedInput& due : inputs_.advance_to(now_ns)) out.push_back(std::move(due));
    return out;
  } catch (const std::runtime_error&) {
    gone_ = true;  // a GPIO expander on USB or I2C can vanish too
    return {};
  }
}

}  // namespace hatchlight::inputd
