#include "hotplug/device_nodes.h"

#include <algorithm>
#include <filesystem>

namespace hatchlight::hotplug {

std::vector<std::string> list_device_nodes(const std::string& directory, std::string_view prefix) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(directory, error)) {
    std::string name = entry.path().filename().string();
    if (name.starts_with(prefix)) names.push_back(std::move(name));
  }
  // Shorter first, then alphabetical: the node numbers' own order.
  std::sort(names.begin(), names.end(), [](const std::string& x, const std::string& y) {
    return x.size() != y.size() ? x.size() < y.size() : x < y;
  });
  for (std::string& name : names) name = directory + "/" + name;
  return names;
}

}  // namespace hatchlight::hotplug
