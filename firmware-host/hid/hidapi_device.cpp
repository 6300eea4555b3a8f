#include "hid/hidapi_device.h"

#include <hidapi.h>

#include <array>
#include <cstdio>
#include <cwchar>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <utility>

namespace hatchlight::hid {

namespace {

// Largest report the kernel hands out (HID_MAX_BUFFER_SIZE).
constexpr std::size_t kMaxReportBytes = 16384;

std::string narrow(const wchar_t* text) {
  if (text == nullptr) return "unknown error";
  std::string out;
  for (; *text != L'\0'; ++text) out.push_back(*text < 0x80 ? static_cast<char>(*text) : '?');
  return out;
}

hid_device* checked_open(hid_device* device, const std::string& what) {
  if (device == nullptr)
    throw std::runtime_error("hid: cannot open " + what + ": " + narrow(hid_error(nullptr)));
  if (hid_set_nonblocking(device, 1) != 0) {
    hid_close(device);
    throw std::runtime_error("hid: cannot make " + what + " non-blocking");
  }
  return device;
}

}  // namespace

std::string hidraw_report_descriptor_path(const std::string& device_path) {
  const auto slash = device_path.rfind('/');
  const std::string node = slash == std::string::npos ? device_path : device_path.substr(slash + 1);
  return "/sys/class/hidraw/" + node + "/device/report_descriptor";
}

HidapiDevice HidapiDevice::open_path(const std::string& path) {
  if (hid_init() != 0) throw std::runtime_error("hid: hid_init failed");
  return HidapiDevice(checked_open(hid_open_path(path.c_str()), path), path);
}

HidapiDevice HidapiDevice::open_ids(std::uint16_t vendor_id, std::uint16_t product_id) {
  if (hid_init() != 0) throw std::runtime_error("hid: hid_init failed");
  // Enumerate rather than hid_open(): the path is needed to find the descriptor.
  hid_device_info* devices = hid_enumerate(vendor_id, product_id);
  if (devices == nullptr) {
    std::array<char, 16> ids{};
    std::snprintf(ids.data(), ids.size(), "%04x:%04x", vendor_id, product_id);
    throw std::runtime_error(std::string("hid: no device ") + ids.data());
  }
  const std::string path = devices->path;
  hid_free_enumeration(devices);
  return open_path(path);
}

HidapiDevice::HidapiDevice(HidapiDevice&& other) noexcept
    : device_(std::exchange(other.device_, nullptr)), path_(std::move(other.path_)) {}

HidapiDevice& HidapiDevice::operator=(HidapiDevice&& other) noexcept {
  if (this != &other) {
    if (device_ != nullptr) hid_close(device_);
    device_ = std::exchange(other.device_, nullptr);
    path_ = std::move(other.path_);
  }
  return *this;
}

HidapiDevice::~HidapiDevice() {
  if (device_ != nullptr) hid_close(device_);
}

std::vector<std::uint8_t> HidapiDevice::read_report_descriptor() const {
  const std::string sysfs_path = hidraw_report_descriptor_path(path_);
  std::ifstream file(sysfs_path, std::ios::binary);
  if (!file) throw std::runtime_error("hid: cannot read " + sysfs_path);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

HidReadResult HidapiDevice::read() {
  std::vector<std::uint8_t> report(kMaxReportBytes);
  const int length = hid_read(device_, report.data(), report.size());
  if (length < 0) return DeviceGone{};
  if (length == 0) return NoReport{};
  report.resize(static_cast<std::size_t>(length));
  return report;
}

}  // namespace hatchlight::hid
