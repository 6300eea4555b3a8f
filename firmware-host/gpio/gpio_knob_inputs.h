#pragma once
// A GPIO knob as input events: A/B edges become `turn` detents (accelerated when configured),
// the push switch's edges become debounced Press/Release of `button`. Pure: the libgpiod
// backend hands it edges and the daemon's clock; tests hand it generated traces.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "gpio/button_debouncer.h"
#include "gpio/edge_event.h"
#include "gpio/rotary_acceleration.h"
#include "gpio/rotary_encoder.h"
#include "mapping/input_event.h"

namespace hatchlight::gpio {

struct GpioKnobSetup {
  std::string turn_input = {};    // what A/B drive, e.g. "knob0"
  std::string button_input = {};  // what SW drives; empty when the knob has no switch
  RotaryEncoderConfig encoder = {};
  std::optional<AccelerationConfig> acceleration = {};
  ButtonConfig button = {};
};

class GpioKnobInputs {
 public:
  GpioKnobInputs(GpioKnobSetup setup, const LineLevels& initial);

  // Edges in time order, as the backend read them.
  std::vector<mapping::TimedInput> on_edges(std::span<const EdgeEvent> edges);
  // Fires what the reorder window and the debouncer hold back by now_ns.
  std::vector<mapping::TimedInput> advance_to(std::int64_t now_ns);
  std::optional<std::int64_t> next_deadline_ns() const;

 private:
  void add_steps(const std::vector<EncoderStep>& steps, std::vector<mapping::TimedInput>& out);
  void add_button_events(const std::vector<ButtonEvent>& events,
                         std::vector<mapping::TimedInput>& out) const;

  GpioKnobSetup setup_;
  RotaryEncoder encoder_;
  ButtonDebouncer debouncer_;
  std::optional<std::int64_t> last_step_ns_;
};

}  // namespace hatchlight::gpio
