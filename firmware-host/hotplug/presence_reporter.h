#pragma once
// Decides what to say about a configured device's presence, so a kiosk log shows "absent"
// once, not every rescan: the first miss is reported, repeated misses are not; an arrival and
// an unplug are each reported once. Pure.
#include <map>
#include <optional>
#include <string>

namespace hatchlight::hotplug {

enum class PresenceChange { absent, appeared, unplugged };

class PresenceReporter {
 public:
  // The result of looking for `device` now; what to report, if anything.
  std::optional<PresenceChange> observe(const std::string& device, bool present);

 private:
  std::map<std::string, bool> present_;  // last known presence per device
};

}  // namespace hatchlight::hotplug
