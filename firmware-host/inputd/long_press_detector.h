#pragma once
// Long presses for every source alike (GPIO switch, HID button, evdev key, sim timeline): a
// Press not followed by its Release within `long_press_ns` adds a LongPress, timed when the
// hold became long. Pure: the daemon feeds it inputs and its clock.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mapping/input_event.h"

namespace hatchlight::inputd {

class LongPressDetector {
 public:
  explicit LongPressDetector(std::int64_t long_press_ns) : long_press_ns_(long_press_ns) {}

  // Watches one input (in time order); the input itself passes through unchanged.
  void observe(const mapping::TimedInput& input);
  // LongPress events due by now_ns.
  std::vector<mapping::TimedInput> advance_to(std::int64_t now_ns);
  std::optional<std::int64_t> next_deadline_ns() const;

 private:
  std::int64_t long_press_ns_;
  std::map<std::string, std::int64_t> due_ns_;  // held buttons not yet long, by input
};

}  // namespace hatchlight::inputd
