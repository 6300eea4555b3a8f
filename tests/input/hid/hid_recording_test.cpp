#include "hid/hid_recording.h"

#include <gtest/gtest.h>

#include <sstream>

namespace hatchlight::hid {
namespace {

HidRecording read(const std::string& text) {
  std::istringstream in(text);
  return read_hid_recording(in, "dial.hid");
}

std::string error_of(const std::string& text) {
  try {
    read(text);
  } catch (const HidRecordingError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(HidRecording, MoreReportsThanTheCapAreRefusedWithTheNumbers) {
  std::string text = "R: 1 05\n";
  for (std::size_t i = 0; i <= kMaxHidRecordingReports; ++i) text += "E: 0.000001 1 01\n";
  EXPECT_EQ(error_of(text), "dial.hid:" + std::to_string(kMaxHidRecordingReports + 2) +
                                ": E: more than " + std::to_string(kMaxHidRecordingReports) +
                                " reports; at most that many in a recording");
}

TEST(HidRecording, ReadsAllLineKinds) {
  const HidRecording recording = read(
      "# hid-recorder output\n"
      "D: 0\n"
      "R: 4 05 01 09 38\n"
      "N: Some Knob (v2)\n"
      "P: usb-0000:00:14.0-1/input0\n"
      "I: 3 045e 091b\n"
      "# turned once\n"
      "E: 0.000022 2 01 ff\n"
      "E: 12.500000 1 7f\r\n");
  EXPECT_EQ(recording.report_descriptor, (std::vector<std::uint8_t>{0x05, 0x01, 0x09, 0x38}));
  EXPECT_EQ(recording.name, "Some Knob (v2)");
  EXPECT_EQ(recording.physical_path, "usb-0000:00:14.0-1/input0");
  EXPECT_EQ(recording.bus, 3u);
  EXPECT_EQ(recording.vendor_id, 0x045e);
  EXPECT_EQ(recording.product_id, 0x091b);
  ASSERT_EQ(recording.reports.size(), 2u);
  EXPECT_EQ(recording.reports[0].t_us, 22);
  EXPECT_EQ(recording.reports[0].bytes, (std::vector<std::uint8_t>{0x01, 0xFF}));
  EXPECT_EQ(recording.reports[0].source_line, 8);
  EXPECT_EQ(recording.reports[1].t_us, 12'500'000);
}

TEST(HidRecording, ErrorsNameFileLineAndField) {
  EXPECT_EQ(error_of("R: 2 05 01\nE: 0.1 1 00\n"),
            "dial.hid:2: timestamp: expected <seconds>.<6-digit microseconds>, got '0.1'");
  EXPECT_EQ(error_of("R: 3 05 01\n"), "dial.hid:1: descriptor length: says 3 bytes, line has 2");
  EXPECT_EQ(error_of("R: 2 05 0g\n"),
            "dial.hid:1: descriptor byte 2: expected a hex number, got '0g'");
  EXPECT_EQ(error_of("R: 1 05\nE: 0.000001 2 01 100\n"),
            "dial.hid:2: report byte 2: expected two hex digits, got '100'");
  EXPECT_EQ(error_of("R: 1 05\nI: 3 zz 1\n"),
            "dial.hid:2: vendor id: expected a hex number, got 'zz'");
  EXPECT_EQ(error_of("R: 1 05\nQ: what\n"), "dial.hid:2: tag: unknown tag 'Q'");
  EXPECT_EQ(error_of("R: 1 05\nD: 1\n"),
            "dial.hid:2: D: only single-device recordings (D: 0) are supported");
  EXPECT_EQ(error_of("N: nothing\n"), "dial.hid: no 'R:' report descriptor line");
}

}  // namespace
}  // namespace hatchlight::hid
