#include "inputd/long_press_detector.h"

#include <algorithm>

namespace hatchlight::inputd {

using mapping::InputEvent;

void LongPressDetector::observe(const mapping::TimedInput& input) {
  if (input.event.kind == InputEvent::Kind::Press) {
    due_ns_[input.event.input] = input.t_ns + long_press_ns_;
  } else if (input.event.kind == InputEvent::Kind::Release) {
    due_ns_.erase(input.event.input);
  }
}

std::vector<mapping::TimedInput> LongPressDetector::advance_to(std::int64_t now_ns) {
  std::vector<mapping::TimedInput> fired;
  for (auto held = due_ns_.begin(); held != due_ns_.end();) {
    if (held->second > now_ns) {
      ++held;
      continue;
    }
    fired.push_back(
        {held->second, InputEvent{.input = held->first, .kind = InputEvent::Kind::LongPress}});
    held = due_ns_.erase(held);
  }
  std::sort(fired.begin(), fired.end(),
            [](const auto& x, const auto& y) { return x.t_ns < y.t_ns; });
  return fired;
}

std::optional<std::int64_t> LongPressDetector::next_deadline_ns() const {
  if (due_ns_.empty()) return std::nullopt;
  return std::min_element(due_ns_.begin(), due_ns_.end(),
                          [](const auto& x, const auto& y) { return x.second < y.second; })
      ->second;
}

}  // namespace hatchlight::inputd
