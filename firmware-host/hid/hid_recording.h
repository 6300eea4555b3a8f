#pragma once
// Reader for hid-tools' hid-recorder files:
//   # comment          R: <len> <hex bytes>   report descriptor
//   N: <name>          P: <physical path>     I: <bus> <vid> <pid>   (hex)
//   E: <sec>.<usec> <len> <hex bytes>         one input report
// A `D: <n>` line (device number, written for multi-device recordings) must be 0:
// one recording, one device.
#include <cstddef>
#include <cstdint>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace hatchlight::hid {

struct RecordedReport {
  std::int64_t t_us = 0;  // microseconds since the recording started
  std::vector<std::uint8_t> bytes;
  int source_line = 0;  // where it came from, for messages
};

struct HidRecording {
  std::string name;
  std::string physical_path;
  std::uint32_t bus = 0;
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::vector<std::uint8_t> report_descriptor;
  std::vector<RecordedReport> reports;
};

// Message: "<source>:<line>: <field>: <what is wrong>".
class HidRecordingError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An hour of a controller reporting at 125 Hz is 450 000 reports, some 70 bytes each in memory
// (35 MB at the cap). Past it the recording is refused at the first report over.
inline constexpr std::size_t kMaxHidRecordingReports = 500'000;
// About 45 bytes an E: line for an 8-byte report: kMaxHidRecordingReports of them with room for
// longer reports. A bigger file is refused unread (decode-hid).
inline constexpr std::size_t kMaxHidRecordingBytes = 32'000'000;

// Throws HidRecordingError for malformed lines and for a file without an R: line.
HidRecording read_hid_recording(std::istream& in, const std::string& source_name);

}  // namespace hatchlight::hid
