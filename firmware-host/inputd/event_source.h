#pragma once
// One open device as the device set sees it: fds to poll, and the inputs it turns kernel
// events into. A read error marks it gone (an unplug); the device set then drops it and
// waits for hotplug.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mapping/input_event.h"

namespace hatchlight::inputd {

class EventSource {
 public:
  virtual ~EventSource() = default;
  virtual std::vector<int> fds() const = 0;
  // One of fds() is readable: reads all that is pending.
  virtual std::vector<mapping::TimedInput> on_readable(std::int64_t now_ns) = 0;
  // Decoder timers (reorder window, debounce) due by now_ns; a source whose kernel events
  // are already decoded (evdev, HID) has none.
  virtual std::vector<mapping::TimedInput> advance_to(std::int64_t /*now_ns*/) { return {}; }
  virtual std::optional<std::int64_t> next_deadline_ns() const { return std::nullopt; }
  virtual bool gone() const = 0;
  // The device node or chip it holds (not opened twice), for logs.
  virtual const std::string& node() const = 0;
};

}  // namespace hatchlight::inputd
