#pragma once
// One thing a person did to an input, as plain values. Every source produces these — the GPIO
// quadrature decoder, the HID report decoder, the sim timeline — and the mapping consumes them.
#include <cstdint>
#include <string>

namespace hatchlight::mapping {

struct InputEvent {
  enum class Kind { Turn, Press, Release };
  std::string input;           // "knob0", "button0", ...
  Kind kind = Kind::Turn;
  std::int64_t detents = 0;    // Turn: signed number of detents, clockwise positive
  bool operator==(const InputEvent&) const = default;
};

}  // namespace hatchlight::mapping
