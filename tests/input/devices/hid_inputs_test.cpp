// HID reports to inputs: relative dials, absolute axes, buttons, quirks, and the real
// controllers' descriptors from ../shared/data/hid.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "hid/hid_inputs.h"
#include "hid/hid_recording.h"
#include "hid/hid_usage_name.h"
#include "inputd/device_config.h"
#include "inputd/device_quirks.h"
#include "inputd/hid_matching.h"
#include "knob_box_descriptor.h"

namespace hatchlight::hid {
namespace {

using mapping::InputEvent;
using mapping::TimedInput;

std::vector<TimedInput> feed(HidInputs& inputs, const ReportDescriptor& descriptor,
                             std::vector<std::uint8_t> report, std::int64_t t_ns) {
  return inputs.on_report(decode_input_report(descriptor, report), t_ns);
}

TEST(HidInputs, DialTurnsSliderPositionsButtonPresses) {
  const ReportDescriptor descriptor = parse_report_descriptor(kKnobBox);
  HidInputs inputs(descriptor, {{kDial, "knob0"}, {kSlider, "slider0"}, {kButton1, "button0"}});
  // First report: slider at 10 (a position), dial +2, button up (nothing).
  EXPECT_EQ(feed(inputs, descriptor, {0x00, 0x02, 10}, 100),
            (std::vector<TimedInput>{
                {100, InputEvent{.input = "knob0", .kind = InputEvent::Kind::Turn, .detents = 2}},
                {100, InputEvent{.input = "slider0",
                                 .kind = InputEvent::Kind::Position,
                                 .position = 10,
                                 .position_min = 0,
                                 .position_max = 255}}}));
  // Button down, dial -1 (0xff), slider unchanged: no new position.
  EXPECT_EQ(feed(inputs, descriptor, {0x01, 0xff, 10}, 200),
            (std::vector<TimedInput>{
                {200, InputEvent{.input = "knob0", .kind = InputEvent::Kind::Turn, .detents = -1}},
                {200, InputEvent{.input = "button0", .kind = InputEvent::Kind::Press}}}));
  EXPECT_EQ(feed(inputs, descriptor, {0x00, 0x00, 10}, 300),
            (std::vector<TimedInput>{
                {300, InputEvent{.input = "button0", .kind = InputEvent::Kind::Release}}}));
}

TEST(HidInputs, CountsPerDetentCarriesRemainders) {
  const ReportDescriptor descriptor = parse_report_descriptor(kKnobBox);
  HidInputs inputs(descriptor, {{.usage = kDial, .input = "knob0", .counts_per_detent = 4}});
  int total = 0;
  for (int i = 0; i < 10; ++i) {
    for (const TimedInput& input : feed(inputs, descriptor, {0, 0x03, 0}, i))
      total += static_cast<int>(input.event.detents);
  }
  EXPECT_EQ(total, 7);  // 30 counts = 7 detents, 2 counts pending
}

TEST(HidInputs, WrappingCounterQuirkTakesTheShortWayRound) {
  const ReportDescriptor descriptor = parse_report_descriptor(kKnobBox);
  HidInputs inputs(descriptor, {{.usage = kSlider, .input = "jog", .wrap_modulus = 256}});
  EXPECT_TRUE(feed(inputs, descriptor, {0, 0, 254}, 1).empty());  // sets where the counter is
  auto turned = feed(inputs, descriptor, {0, 0, 1}, 2);           // 254 -> 1: +3 through the wrap
  ASSERT_EQ(turned.size(), 1u);
  EXPECT_EQ(turned[0].event.detents, 3);
  turned = feed(inputs, descriptor, {0, 0, 250}, 3);  // 1 -> 250: -7
  ASSERT_EQ(turned.size(), 1u);
  EXPECT_EQ(turned[0].event.detents, -7);
}

std::filesystem::path shared_hid(const std::string& file) {
  return std::filesystem::path(HATCHLIGHT_SHARED_DATA_DIR) / "hid" / file;
}

HidRecording read_shared(const std::string& file) {
  std::ifstream in(shared_hid(file));
  return read_hid_recording(in, file);
}

inputd::HidControllerDevice usage_default() {
  auto config = inputd::load_device_config(HATCHLIGHT_SOURCE_DIR "/config/inputd.toml");
  if (!config) ADD_FAILURE() << config.error().describe();
  return config.value().hid.at(0);
}

// The shipped usage-based default picks up each real dial controller, and only those.
TEST(RecordedControllers, UsageDefaultMatchesTheDialControllers) {
  if (!std::filesystem::exists(shared_hid("SOURCES.md")))
    GTEST_SKIP() << "no ../shared/data/hid recordings here";
  const inputd::HidControllerDevice any_dial = usage_default();
  struct Expect {
    const char* file;
    bool matches;
  };
  for (const Expect& expect :
       {Expect{"surface-dial_045e_091b.hid", true}, Expect{"huion-kd200_256c_0064_if0.hid", true},
        Expect{"xp-pen-ack05_28bd_0202_if2.hid", true},
        Expect{"genius-gila_0458_0138_if2.hid", false},
        Expect{"apple-ir-remote_05ac_8242.hid", false}}) {
    const HidRecording recording = read_shared(expect.file);
    const ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
    const auto routes =
        inputd::hid_routes_for(any_dial, descriptor, recording.vendor_id, recording.product_id);
    EXPECT_EQ(routes.has_value(), expect.matches) << expect.file;
  }
}

TEST(RecordedControllers, SurfaceDialDialIsRelativeAndGetsItsDetentQuirk) {
  if (!std::filesystem::exists(shared_hid("surface-dial_045e_091b.hid")))
    GTEST_SKIP() << "no ../shared/data/hid recordings here";
  const HidRecording recording = read_shared("surface-dial_045e_091b.hid");
  const ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
  const auto routes = inputd::hid_routes_for(usage_default(), descriptor, recording.vendor_id,
                                             recording.product_id);
  ASSERT_TRUE(routes);
  const auto dial = std::find_if(routes->begin(), routes->end(),
                                 [](const HidRoute& r) { return r.usage == kDial; });
  ASSERT_NE(dial, routes->end());
  EXPECT_EQ(dial->counts_per_detent, 100.0);
  // 250 counts of Dial (tenths of a degree) in one report = 2 detents, 50 pending.
  HidInputs inputs(descriptor, {*dial});
  DecodedReport report{.report_id = 1,
                       .fields = {{.page = 0x01, .usage = 0x37, .value = 250, .relative = true}}};
  const auto turned = inputs.on_report(report, 5);
  ASSERT_EQ(turned.size(), 1u);
  EXPECT_EQ(turned[0].event.detents, 2);
}

TEST(RecordedControllers, XpPenWheelTurnsBothWays) {
  if (!std::filesystem::exists(shared_hid("xp-pen-ack05_28bd_0202_if2.hid")))
    GTEST_SKIP() << "no ../shared/data/hid recordings here";
  const HidRecording recording = read_shared("xp-pen-ack05_28bd_0202_if2.hid");
  const ReportDescriptor descriptor = parse_report_descriptor(recording.report_descriptor);
  const auto routes = inputd::hid_routes_for(usage_default(), descriptor, recording.vendor_id,
                                             recording.product_id);
  ASSERT_TRUE(routes);
  HidInputs inputs(descriptor, *routes);
  // Find the Wheel's report and drive it with generated values through the real layout.
  const auto wheel =
      std::find_if(descriptor.fields.begin(), descriptor.fields.end(), [](const ReportField& f) {
        return f.kind == ReportKind::input && !f.usages.empty() &&
               f.usages[0].first == extended_usage(0x01, 0x38);
      });
  ASSERT_NE(wheel, descriptor.fields.end());
  const ReportLayout* layout = descriptor.find_report(ReportKind::input, wheel->report_id);
  ASSERT_NE(layout, nullptr);
  int total = 0;
  for (std::int64_t value : {1, 1, -1, 1}) {
    std::vector<std::uint8_t> report(1 + (layout->bit_length + 7) / 8, 0);
    report[0] = wheel->report_id;
    const std::uint64_t bits = static_cast<std::uint64_t>(value) & ((1u << wheel->bit_size) - 1);
    for (std::uint32_t bit = 0; bit < wheel->bit_size; ++bit) {
      if ((bits >> bit) & 1)
        report[1 + (wheel->bit_offset + bit) / 8] |= 1 << ((wheel->bit_offset + bit) % 8);
    }
    for (const TimedInput& input : inputs.on_report(decode_input_report(descriptor, report), 0)) {
      EXPECT_EQ(input.event.input, "knob0");
      total += static_cast<int>(input.event.detents);
    }
  }
  EXPECT_EQ(total, 2);
}

TEST(DeviceQuirks, RowsAreUniqueAndExplained) {
  const auto quirks = inputd::device_quirks();
  for (std::size_t i = 0; i < quirks.size(); ++i) {
    EXPECT_FALSE(quirks[i].why.empty());
    EXPECT_EQ(inputd::find_quirk(quirks[i].vendor_id, quirks[i].product_id, quirks[i].usage),
              &quirks[i]);
  }
  EXPECT_EQ(inputd::find_quirk(0x1234, 0x5678, kDial), nullptr);
}

}  // namespace
}  // namespace hatchlight::hid
