#pragma once
// One thing a person did to an input, as plain values. Every source produces these — the GPIO
// quadrature decoder, the HID report decoder, evdev devices, the sim timeline — and the mapping
// consumes them.
#include <cstdint>
#include <string>

namespace hatchlight::mapping {

struct InputEvent {
  enum class Kind {
    Turn,  // a relative control moved by `detents`
    Press,
    Release,
    LongPress,  // a press held past the long-press time (after its Press, before its Release)
    Position,   // an absolute control now reads `position` within [position_min, position_max]
  };
  std::string input;  // "knob0", "button0", ...
  Kind kind = Kind::Turn;
  std::int64_t detents = 0;       // Turn: signed number of detents, clockwise positive
  std::int64_t position = 0;      // Position: the raw reading
  std::int64_t position_min = 0;  // Position: the device's range for it (both 0: unknown)
  std::int64_t position_max = 0;
  bool operator==(const InputEvent&) const = default;
};

// An input event with the CLOCK_MONOTONIC time (ns) at which the kernel saw its cause.
struct TimedInput {
  std::int64_t t_ns = 0;
  InputEvent event;
  bool operator==(const TimedInput&) const = default;
};

}  // namespace hatchlight::mapping
