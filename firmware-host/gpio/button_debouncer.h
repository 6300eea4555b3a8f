#pragma once
// Pure push-button debouncer with long press, driven by timestamps only.
// A level change counts once the raw level has stayed put for `debounce_ns`; a press
// held for `long_press_ns` reports a long press once. Events carry the time at which
// they were confirmed. The caller feeds raw edges with on_level() and, when no edge
// arrives, calls advance_to() by next_deadline_ns() so timers still fire.
#include <cstdint>
#include <optional>
#include <vector>

namespace hatchlight::gpio {

struct ButtonConfig {
  std::int64_t debounce_ns = 5'000'000;
  std::int64_t long_press_ns = 800'000'000;
  bool active_low = true;  // switch to ground with a pull-up: pressed reads 0
};

enum class ButtonEventKind { pressed, released, long_press };

struct ButtonEvent {
  std::int64_t t_ns = 0;
  ButtonEventKind kind = ButtonEventKind::pressed;
  bool operator==(const ButtonEvent&) const = default;
};

class ButtonDebouncer {
 public:
  ButtonDebouncer(const ButtonConfig& config, bool initial_level);

  // A raw level seen at t_ns (times must not go backwards).
  std::vector<ButtonEvent> on_level(std::int64_t t_ns, bool level);
  // Fires the timers that are due by now_ns.
  std::vector<ButtonEvent> advance_to(std::int64_t now_ns);
  // When advance_to() next has something to do, if anything is pending.
  std::optional<std::int64_t> next_deadline_ns() const;

  bool is_pressed() const { return pressed_; }

 private:
  bool is_pressed_level(bool level) const { return level != config_.active_low; }

  ButtonConfig config_;
  bool raw_level_;
  std::int64_t raw_since_ns_ = 0;
  bool pressed_;
  std::optional<std::int64_t> long_press_due_ns_;
};

}  // namespace hatchlight::gpio
