#pragma once
// hidapi 0.13 (hidraw) backend: one open HID device, read without blocking. Built only
// with hidapi. A read error means the device went away: read() says so as a value and
// the caller reopens on hotplug; nothing throws once the device is open.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

struct hid_device_;

namespace hatchlight::hid {

struct NoReport {};    // nothing pending right now
struct DeviceGone {};  // unplugged (or any read error): close and wait for hotplug
using HidReadResult = std::variant<NoReport, std::vector<std::uint8_t>, DeviceGone>;

// hidapi 0.13 has no call for the report descriptor; the kernel shows it in sysfs.
// "/dev/hidraw3" -> "/sys/class/hidraw/hidraw3/device/report_descriptor".
std::string hidraw_report_descriptor_path(const std::string& device_path);

class HidapiDevice {
 public:
  // Both throw std::runtime_error with hidapi's reason when the device cannot be opened.
  static HidapiDevice open_path(const std::string& path);
  static HidapiDevice open_ids(std::uint16_t vendor_id, std::uint16_t product_id);

  HidapiDevice(HidapiDevice&& other) noexcept;
  HidapiDevice& operator=(HidapiDevice&& other) noexcept;
  HidapiDevice(const HidapiDevice&) = delete;
  HidapiDevice& operator=(const HidapiDevice&) = delete;
  ~HidapiDevice();

  const std::string& path() const { return path_; }
  // Throws std::runtime_error when sysfs has no descriptor for this node.
  std::vector<std::uint8_t> read_report_descriptor() const;
  HidReadResult read();

 private:
  HidapiDevice(hid_device_* device, std::string path) : device_(device), path_(std::move(path)) {}

  hid_device_* device_ = nullptr;
  std::string path_;
};

}  // namespace hatchlight::hid
