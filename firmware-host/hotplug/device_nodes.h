#pragma once
// Enumeration at start (and on every hotplug event): the device nodes in a directory whose
// names start with a prefix, e.g. ("/dev", "hidraw") or ("/dev/input", "event").
#include <string>
#include <string_view>
#include <vector>

namespace hatchlight::hotplug {

// Full paths in natural order (event2 before event10); empty when the directory is missing.
std::vector<std::string> list_device_nodes(const std::string& directory, std::string_view prefix);

}  // namespace hatchlight::hotplug
