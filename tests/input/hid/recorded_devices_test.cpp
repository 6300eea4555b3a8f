// Real devices' recordings from ../shared/data/hid (never copied into the repository).
// Descriptors with a publisher's decode (*.decoded.txt) are checked against it item by item.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <sstream>

#include "hid/decode_hid_command.h"
#include "hid/hid_recording.h"
#include "hid/report_decoder.h"
#include "hid/report_descriptor.h"

namespace hatchlight::hid {
namespace {

const std::filesystem::path kDataDir = std::filesystem::path(HATCHLIGHT_SHARED_DATA_DIR) / "hid";

#define SKIP_WITHOUT(file)                         \
  if (!std::filesystem::exists(kDataDir / (file))) \
  GTEST_SKIP() << "recording " << (kDataDir / (file)).string() << " not present (shared data)"

HidRecording load(const std::string& file) {
  std::ifstream in(kDataDir / file);
  return read_hid_recording(in, file);
}

// What the publisher's decode says each main item is.
struct ListedField {
  ReportKind kind;
  std::uint32_t report_id, bit_offset, bit_size, count;
  bool constant, variable, relative;
  std::int64_t logical_minimum, logical_maximum;
  bool operator==(const ListedField&) const = default;
};

std::ostream& operator<<(std::ostream& os, const ListedField& f) {
  return os << "{kind " << static_cast<int>(f.kind) << " id " << f.report_id << " offset "
            << f.bit_offset << " size " << f.bit_size << " count " << f.count << " const "
            << f.constant << " var " << f.variable << " rel " << f.relative << " logical "
            << f.logical_minimum << ".." << f.logical_maximum << "}";
}

// A small interpreter of the decode's text ("Report Size (8)," ...): globals and main items only.
std::vector<ListedField> listed_fields(const std::filesystem::path& decoded_txt) {
  struct Globals {
    std::uint32_t report_id = 0, size = 0, count = 0;
    std::int64_t logical_minimum = 0, logical_maximum = 0;
  } globals;
  std::vector<Globals> stack;
  std::map<std::pair<int, std::uint32_t>, std::uint32_t> offsets;
  std::vector<ListedField> fields;
  const std::regex item(R"(^\s*([A-Za-z ]+?)\s*(?:\((.*)\))?,?\s*(?:;.*)?$)");
  std::ifstream in(decoded_txt);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_match(line, m, item)) continue;
    const std::string name = m[1];
    const std::string arg = m[2];
    if (name == "Report ID") globals.report_id = std::stoul(arg);
    if (name == "Report Size") globals.size = std::stoul(arg);
    if (name == "Report Count") globals.count = std::stoul(arg);
    if (name == "Logical Minimum") globals.logical_minimum = std::stoll(arg);
    if (name == "Logical Maximum") globals.logical_maximum = std::stoll(arg);
    if (name == "Push") stack.push_back(globals);
    if (name == "Pop") {
      globals = stack.back();
      stack.pop_back();
    }
    if ((name == "Input" || name == "Output" || name == "Feature") && globals.count > 0) {
      const ReportKind kind = name == "Input"    ? ReportKind::input
                              : name == "Output" ? ReportKind::output
                                                 : ReportKind::feature;
      std::uint32_t& offset = offsets[{static_cast<int>(kind), globals.report_id}];
      fields.push_back({kind, globals.report_id, offset, globals.size, globals.count,
                        arg.find("Constant") != std::string::npos,
                        arg.find("Variable") != std::string::npos,
                        arg.find("Relative") != std::string::npos, globals.logical_minimum,
                        globals.logical_maximum});
      offset += globals.size * globals.count;
    }
  }
  return fields;
}

class PublishedDecodes : public ::testing::TestWithParam<std::string> {};

TEST_P(PublishedDecodes, ParserAgreesWithThePublishersDecode) {
  const std::string name = GetParam();
  SKIP_WITHOUT(name + ".hid");
  SKIP_WITHOUT(name + ".decoded.txt");
  const ReportDescriptor descriptor =
      parse_report_descriptor(load(name + ".hid").report_descriptor);
  std::vector<ListedField> parsed;
  for (const ReportField& f : descriptor.fields) {
    parsed.push_back({f.kind, f.report_id, f.bit_offset, f.bit_size, f.count, f.is_constant,
                      f.is_variable, f.is_relative, f.logical_minimum, f.logical_maximum});
  }
  const std::vector<ListedField> listed = listed_fields(kDataDir / (name + ".decoded.txt"));
  ASSERT_FALSE(listed.empty());
  EXPECT_EQ(parsed, listed);
}

INSTANTIATE_TEST_SUITE_P(Recordings, PublishedDecodes,
                         ::testing::Values("huion-kd200_256c_0064_if0", "huion-kd200_256c_0064_if1",
                                           "xp-pen-ack05_28bd_0202_if0",
                                           "xp-pen-ack05_28bd_0202_if1",
                                           "xp-pen-ack05_28bd_0202_if2"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

TEST(RecordedDevices, EveryRecordingParses) {
  if (!std::filesystem::exists(kDataDir)) GTEST_SKIP() << kDataDir << " not present (shared data)";
  int recordings = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDataDir)) {
    if (entry.path().extension() != ".hid") continue;
    const HidRecording recording = load(entry.path().filename().string());
    const ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
    for (const RecordedReport& report : recording.reports) {
      EXPECT_NO_THROW(decode_input_report(descriptor, report.bytes))
          << entry.path() << ":" << report.source_line;
    }
    ++recordings;
  }
  EXPECT_GT(recordings, 0);
}

TEST(RecordedDevices, AppleRemoteReportsCarryTheirBytes) {
  SKIP_WITHOUT("apple-ir-remote_05ac_8242.hid");
  const HidRecording recording = load("apple-ir-remote_05ac_8242.hid");
  EXPECT_EQ(recording.vendor_id, 0x05ac);
  EXPECT_EQ(recording.product_id, 0x8242);
  const ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
  ASSERT_EQ(recording.reports.size(), 14u);
  for (const RecordedReport& report : recording.reports) {
    const DecodedReport decoded = decode_input_report(descriptor, report.bytes);
    EXPECT_TRUE(decoded.report_id == 0x25 || decoded.report_id == 0x26);
    ASSERT_EQ(decoded.fields.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) {
      EXPECT_EQ(decoded.fields[i].page, 0x0C);
      EXPECT_EQ(decoded.fields[i].value, report.bytes[i + 1]);
    }
  }
}

TEST(RecordedDevices, GeniusVendorReportWithoutReportId) {
  SKIP_WITHOUT("genius-gila_0458_0138_if2.hid");
  const HidRecording recording = load("genius-gila_0458_0138_if2.hid");
  const ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
  EXPECT_FALSE(descriptor.uses_report_ids);
  ASSERT_EQ(recording.reports.size(), 2u);
  const DecodedReport decoded = decode_input_report(descriptor, recording.reports[0].bytes);
  EXPECT_EQ(decoded.report_id, 0);
  std::vector<std::int64_t> values;
  for (const DecodedField& f : decoded.fields) {
    EXPECT_EQ(f.page, 0xFF00);
    EXPECT_EQ(f.usage, 0x30);
    values.push_back(f.value);
  }
  EXPECT_EQ(values, (std::vector<std::int64_t>{0x07, 0x41, 0x01, 0xF0, 0x03, 0, 0, 0}));
}

TEST(RecordedDevices, SurfaceDialMultiplierBelongsToTheDial) {
  SKIP_WITHOUT("surface-dial_045e_091b.hid");
  const HidRecording recording = load("surface-dial_045e_091b.hid");
  ASSERT_EQ(recording.report_descriptor.size(), 488u);
  const ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
  const ReportLayout* report1 = descriptor.find_report(ReportKind::input, 1);
  ASSERT_NE(report1, nullptr);
  // Button, touch, 6 padding, dial 16, X 16, Y 16, width 8.
  EXPECT_EQ(report1->bit_length, 64u);
  std::vector<ExtendedUsage> multiplied;
  for (const ReportField& f : descriptor.fields) {
    if (f.kind == ReportKind::input && f.resolution_multiplier != 1.0)
      multiplied.push_back(f.variable_usage(0));
  }
  EXPECT_EQ(multiplied,
            (std::vector<ExtendedUsage>{extended_usage(usage_pages::generic_desktop, 0x37)}));
  // Dial turned one unit back, button down: button 1, touch 0, dial -1, X 0, Y 0.
  const DecodedReport turn = decode_input_report(
      descriptor, std::vector<std::uint8_t>{1, 0x01, 0xFF, 0xFF, 0, 0, 0, 0, 0});
  ASSERT_GE(turn.fields.size(), 3u);
  EXPECT_EQ(turn.fields[0].value, 1);
  EXPECT_EQ(turn.fields[2].usage, 0x37);
  EXPECT_EQ(turn.fields[2].value, -1);
  EXPECT_TRUE(turn.fields[2].relative);
  EXPECT_DOUBLE_EQ(turn.fields[2].resolution_multiplier, 3600.0);
}

TEST(DecodeHidCommand, PrintsOneJsonObjectPerReport) {
  SKIP_WITHOUT("apple-ir-remote_05ac_8242.hid");
  CLI::App app("test");
  add_decode_hid_command(app);
  const std::string path = (kDataDir / "apple-ir-remote_05ac_8242.hid").string();
  const char* argv[] = {"inputd", "decode-hid", path.c_str()};
  std::ostringstream out;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  int exit_code = 0;
  try {
    app.parse(3, argv);
  } catch (const CLI::Error& error) {
    exit_code = error.get_exit_code();
  }
  std::cout.rdbuf(old_out);
  EXPECT_EQ(exit_code, 0);
  std::istringstream lines(out.str());
  std::vector<std::string> objects;
  for (std::string line; std::getline(lines, line);) objects.push_back(line);
  ASSERT_EQ(objects.size(), 14u);
  EXPECT_EQ(
      objects[0],
      R"({"t":2.2e-05,"report_id":37,"fields":[{"page":12,"usage":0,"value":135,"relative":false},)"
      R"({"page":12,"usage":0,"value":238,"relative":false},{"page":12,"usage":0,"value":163,"relative":false},)"
      R"({"page":12,"usage":0,"value":11,"relative":false}]})");
}

}  // namespace
}  // namespace hatchlight::hid
