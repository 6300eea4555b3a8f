// hid-recorder files: read, then decode every report as `decode-hid` does; errors are the
// reader's/parser's/decoder's exceptions, never a crash.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "hid/hid_recording.h"
#include "hid/report_decoder.h"
#include "hid/report_descriptor.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hatchlight::hid;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    HidRecording recording = read_hid_recording(in, "fuzz.hid");
    ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
    for (const RecordedReport& report : recording.reports) {
      try {
        decode_input_report(descriptor, report.bytes);
      } catch (const ReportDecodeError&) {
      }
    }
  } catch (const HidRecordingError&) {
  } catch (const DescriptorError&) {
  }
  return 0;
}
