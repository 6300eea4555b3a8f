#include "hid/sysfs_report_descriptor.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

namespace hatchlight::hid {

std::string hidraw_report_descriptor_path(const std::string& device_path) {
  const auto slash = device_path.rfind('/');
  const std::string node = slash == std::string::npos ? device_path : device_path.substr(slash + 1);
  return "/sys/class/hidraw/" + node + "/device/report_descriptor";
}

std::vector<std::uint8_t> read_sysfs_report_descriptor(const std::string& device_path) {
  const std::string sysfs_path = hidraw_report_descriptor_path(device_path);
  std::ifstream file(sysfs_path, std::ios::binary);
  if (!file) throw std::runtime_error("hid: cannot read " + sysfs_path);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

}  // namespace hatchlight::hid
