#pragma once
// A configured GPIO knob on its libgpiod lines. Built only with libgpiod.
#include "gpio/gpio_knob_inputs.h"
#include "gpio/gpiod_encoder_lines.h"
#include "inputd/device_config.h"
#include "inputd/event_source.h"

namespace hatchlight::inputd {

// The pure decoder setup for a [gpio.NAME] table.
gpio::GpioKnobSetup gpio_knob_setup(const GpioKnobDevice& device);

class GpioKnobSource : public EventSource {
 public:
  // Throws std::runtime_error when the chip or a line cannot be had.
  explicit GpioKnobSource(const GpioKnobDevice& device);

  std::vector<int> fds() const override { return lines_.event_fds(); }
  std::vector<mapping::TimedInput> on_readable(std::int64_t now_ns) override;
  std::vector<mapping::TimedInput> advance_to(std::int64_t now_ns) override {
    return inputs_.advance_to(now_ns);
  }
  std::optional<std::int64_t> next_deadline_ns() const override {
    return inputs_.next_deadline_ns();
  }
  bool gone() const override { return gone_; }
  const std::string& node() const override { return chip_; }

 private:
  std::string chip_;
  gpio::GpiodEncoderLines lines_;
  gpio::GpioKnobInputs inputs_;
  bool gone_ = false;
};

}  // namespace hatchlight::inputd
