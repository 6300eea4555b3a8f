#pragma once
// One HID device's input reports, one read at a time with a timeout: what the reader thread
// (report_reader_thread.h) calls. hidapi implements it for the daemon (hidapi_backend.h);
// tests implement it with recorded reports and a simulated unplug.
#include <chrono>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace hatchlight::hid {

struct ReadTimedOut {};
struct DeviceGone {
  std::string why;  // e.g. hidapi's error after an unplug
};
using ReportRead = std::variant<ReadTimedOut, std::vector<std::uint8_t>, DeviceGone>;

class ReportReader {
 public:
  virtual ~ReportReader() = default;
  // Waits at most `timeout` for the next input report. Not called again after DeviceGone.
  virtual ReportRead read_report(std::chrono::milliseconds timeout) = 0;
};

}  // namespace hatchlight::hid
