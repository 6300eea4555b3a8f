#pragma once
// hidapi 0.13 (hidraw) backend, built only with hidapi: the daemon's HID devices are listed
// with hid_enumerate and read with hid_read_timeout. Thin on purpose: it copies hidapi's
// records into plain values and reads bytes; matching and decoding are elsewhere.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hid/hid_device_entry.h"
#include "hid/report_reader.h"

struct hid_device_;

namespace hatchlight::hid {

// Every HID device hidapi can see now (hid_enumerate(0, 0)). Throws std::runtime_error
// when hidapi cannot start.
std::vector<HidDeviceEntry> enumerate_hid_devices();

// One open device. hidapi is called from one thread at a time per device: the reader thread
// reads, and closes only after that thread has stopped.
class HidapiDevice : public ReportReader {
 public:
  // Throws std::runtime_error naming the path and hidapi's reason (permission, no device).
  static std::unique_ptr<HidapiDevice> open_path(const std::string& path);
  HidapiDevice(const HidapiDevice&) = delete;
  HidapiDevice& operator=(const HidapiDevice&) = delete;
  ~HidapiDevice() override;

  // hid_read_timeout; a read error (an unplug) is DeviceGone with hidapi's reason.
  ReportRead read_report(std::chrono::milliseconds timeout) override;

 private:
  // Largest report the kernel hands out (HID_MAX_BUFFER_SIZE).
  static constexpr std::size_t kMaxReportBytes = 16384;

  explicit HidapiDevice(hid_device_* device) : device_(device) {}

  hid_device_* device_;
  std::array<std::uint8_t, kMaxReportBytes> buffer_{};
};

}  // namespace hatchlight::hid
