#include "gpio/button_debouncer.h"

namespace hatchlight::gpio {

ButtonDebouncer::ButtonDebouncer(const ButtonConfig& config, bool initial_level)
    : config_(config), raw_level_(initial_level), pressed_(is_pressed_level(initial_level)) {}

std::vector<ButtonEvent> ButtonDebouncer::on_level(std::int64_t t_ns, bool level) {
  std::vector<ButtonEvent> events = advance_to(t_ns);
  if (level != raw_level_) {
    raw_level_ = level;
    raw_since_ns_ = t_ns;
  }
  return events;
}

std::optional<std::int64_t> ButtonDebouncer::next_deadline_ns() const {
  if (is_pressed_level(raw_level_) != pressed_) return raw_since_ns_ + config_.debounce_ns;
  return long_press_due_ns_;
}

std::vector<ButtonEvent> ButtonDebouncer::advance_to(std::int64_t now_ns) {
  std::vector<ButtonEvent> events;
  // At most two timers can be due (a settled change, then a long press), in time order.
  for (auto due = next_deadline_ns(); due && *due <= now_ns; due = next_deadline_ns()) {
    if (is_pressed_level(raw_level_) != pressed_) {
      pressed_ = !pressed_;
      events.push_back({*due, pressed_ ? ButtonEventKind::pressed : ButtonEventKind::released});
      long_press_due_ns_.reset();
      if (pressed_) long_press_due_ns_ = *due + config_.long_press_ns;
    } else {
      events.push_back({*due, ButtonEventKind::long_press});
      long_press_due_ns_.reset();
    }
  }
  return events;
}

}  // namespace hatchlight::gpio
