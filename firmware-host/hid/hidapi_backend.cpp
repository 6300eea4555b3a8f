#include "hid/hidapi_backend.h"

#include <hidapi.h>

#include <cwchar>
#include <stdexcept>

namespace hatchlight::hid {

namespace {

// hidapi's strings are wide; ours are for logs, so non-ASCII becomes '?'.
std::string narrow(const wchar_t* text) {
  std::string out;
  for (; text != nullptr && *text != L'\0'; ++text)
    out.push_back(*text < 0x80 ? static_cast<char>(*text) : '?');
  return out;
}

std::string error_text(const wchar_t* text) {
  const std::string error = narrow(text);
  return error.empty() ? "unknown error" : error;
}

void start_hidapi() {
  if (hid_init() != 0)
    throw std::runtime_error("hid: hid_init failed: " + error_text(hid_error(nullptr)));
}

}  // namespace

std::vector<HidDeviceEntry> enumerate_hid_devices() {
  start_hidapi();
  hid_device_info* const devices = hid_enumerate(0, 0);
  std::vector<HidDeviceEntry> entries;
  for (const hid_device_info* info = devices; info != nullptr; info = info->next) {
    entries.push_back({.path = info->path != nullptr ? info->path : "",
                       .vendor_id = info->vendor_id,
                       .product_id = info->product_id,
                       .usage_page = info->usage_page,
                       .usage = info->usage,
                       .product = narrow(info->product_string),
                       .interface_number = info->interface_number});
  }
  hid_free_enumeration(devices);
  return entries;
}

std::unique_ptr<HidapiDevice> HidapiDevice::open_path(const std::string& path) {
  start_hidapi();
  hid_device* const device = hid_open_path(path.c_str());
  if (device == nullptr)
    throw std::runtime_error("hid: cannot open " + path + ": " + error_text(hid_error(nullptr)));
  return std::unique_ptr<HidapiDevice>(new HidapiDevice(device));
}

HidapiDevice::~HidapiDevice() { hid_close(device_); }

ReportRead HidapiDevice::read_report(std::chrono::milliseconds timeout) {
  const int length =
      hid_read_timeout(device_, buffer_.data(), buffer_.size(), static_cast<int>(timeout.count()));
  if (length == 0) return ReadTimedOut{};
  if (length > 0) return std::vector<std::uint8_t>(buffer_.begin(), buffer_.begin() + length);
  // A hang-up seen by poll() (the usual unplug) sets no error: hid_error then says "Success".
  const std::string error = error_text(hid_error(device_));
  return DeviceGone{error == "Success" ? "disconnected" : "read failed: " + error};
}

}  // namespace hatchlight::hid
