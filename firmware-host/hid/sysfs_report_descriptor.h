#pragma once
// A hidraw node's report descriptor, read from sysfs: hidapi 0.13 has no call for it.
#include <cstdint>
#include <string>
#include <vector>

namespace hatchlight::hid {

// "/dev/hidraw3" -> "/sys/class/hidraw/hidraw3/device/report_descriptor".
std::string hidraw_report_descriptor_path(const std::string& device_path);
// Throws std::runtime_error naming the sysfs file when it cannot be read.
std::vector<std::uint8_t> read_sysfs_report_descriptor(const std::string& device_path);

}  // namespace hatchlight::hid
