#include "evdev/evdev_inputs.h"

#include <linux/input-event-codes.h>

#include <algorithm>

namespace hatchlight::evdev {

using mapping::InputEvent;
using mapping::TimedInput;

std::vector<TimedInput> EvdevInputs::on_events(std::span<const EvdevEvent> events) {
  std::vector<TimedInput> out;
  for (const EvdevEvent& event : events) {
    if (event.type == EV_SYN && event.code == SYN_DROPPED) {
      dropping_ = true;
      frame_counts_ = 0;
      frame_keys_.clear();
      continue;
    }
    if (event.type == EV_SYN && event.code == SYN_REPORT) {
      if (!dropping_) end_frame(event.t_ns, out);
      dropping_ = false;
      continue;
    }
    if (dropping_) continue;
    if (event.type == EV_REL && !routes_.turn_input.empty() &&
        std::find(routes_.turn_axes.begin(), routes_.turn_axes.end(), event.code) !=
            routes_.turn_axes.end()) {
      frame_counts_ += routes_.invert ? -event.value : event.value;
    } else if (event.type == EV_KEY && !routes_.button_input.empty() && event.value != 2) {
      frame_keys_.push_back(
          {.input = routes_.button_input,
           .kind = event.value != 0 ? InputEvent::Kind::Press : InputEvent::Kind::Release});
    }
  }
  return out;
}

void EvdevInputs::end_frame(std::int64_t t_ns, std::vector<TimedInput>& out) {
  pending_counts_ += frame_counts_;
  frame_counts_ = 0;
  const std::int64_t detents = pending_counts_ / routes_.counts_per_detent;  // truncates to zero
  pending_counts_ -= detents * routes_.counts_per_detent;
  if (detents != 0) {
    out.push_back({t_ns, InputEvent{.input = routes_.turn_input,
                                    .kind = InputEvent::Kind::Turn,
                                    .detents = detents}});
  }
  for (InputEvent& key : frame_keys_) out.push_back({t_ns, std::move(key)});
  frame_keys_.clear();
}

}  // namespace hatchlight::evdev
