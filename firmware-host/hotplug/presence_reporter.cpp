#include "hotplug/presence_reporter.h"

namespace hatchlight::hotplug {

std::optional<PresenceChange> PresenceReporter::observe(const std::string& device, bool present) {
  const auto known = present_.find(device);
  if (known == present_.end()) {
    present_.emplace(device, present);
    return present ? PresenceChange::appeared : PresenceChange::absent;
  }
  if (known->second == present) return std::nullopt;
  known->second = present;
  return present ? PresenceChange::appeared : PresenceChange::unplugged;
}

}  // namespace hatchlight::hotplug
