#include "gpio/gpio_knob_inputs.h"

#include <algorithm>
#include <cmath>

namespace hatchlight::gpio {

using mapping::InputEvent;
using mapping::TimedInput;

GpioKnobInputs::GpioKnobInputs(GpioKnobSetup setup, const LineLevels& initial)
    : setup_(std::move(setup)),
      encoder_(setup_.encoder, initial),
      debouncer_(setup_.button, initial.sw) {}

std::vector<TimedInput> GpioKnobInputs::on_edges(std::span<const EdgeEvent> edges) {
  std::vector<TimedInput> out;
  for (const EdgeEvent& edge : edges) {
    if (edge.line == EncoderLine::sw) {
      add_button_events(debouncer_.on_level(edge.t_ns, edge.edge == Edge::rising), out);
    } else {
      add_steps(encoder_.on_edge(edge), out);
    }
  }
  return out;
}

std::vector<TimedInput> GpioKnobInputs::advance_to(std::int64_t now_ns) {
  std::vector<TimedInput> out;
  add_steps(encoder_.advance_to(now_ns), out);
  add_button_events(debouncer_.advance_to(now_ns), out);
  return out;
}

std::optional<std::int64_t> GpioKnobInputs::next_deadline_ns() const {
  const std::optional<std::int64_t> encoder = encoder_.next_deadline_ns();
  const std::optional<std::int64_t> button = debouncer_.next_deadline_ns();
  if (encoder && button) return std::min(*encoder, *button);
  return encoder ? encoder : button;
}

void GpioKnobInputs::add_steps(const std::vector<EncoderStep>& steps,
                               std::vector<TimedInput>& out) {
  for (const EncoderStep& step : steps) {
    std::int64_t detents = step.direction;
    if (setup_.acceleration) {
      const std::int64_t interval =
          last_step_ns_ ? step.t_ns - *last_step_ns_ : setup_.acceleration->slow_interval_ns;
      detents *= std::max<std::int64_t>(
          1, std::llround(acceleration_gain(*setup_.acceleration, interval)));
    }
    last_step_ns_ = step.t_ns;
    out.push_back({step.t_ns, InputEvent{.input = setup_.turn_input,
                                         .kind = InputEvent::Kind::Turn,
                                         .detents = detents}});
  }
}

void GpioKnobInputs::add_button_events(const std::vector<ButtonEvent>& events,
                                       std::vector<TimedInput>& out) const {
  if (setup_.button_input.empty()) return;
  for (const ButtonEvent& event : events) {
    // Long presses are detected downstream for every source alike (the daemon's
    // LongPressDetector), so the debouncer's own long-press timer is not passed on.
    if (event.kind == ButtonEventKind::long_press) continue;
    out.push_back({event.t_ns, InputEvent{.input = setup_.button_input,
                                          .kind = event.kind == ButtonEventKind::pressed
                                                      ? InputEvent::Kind::Press
                                                      : InputEvent::Kind::Release}});
  }
}

}  // namespace hatchlight::gpio
