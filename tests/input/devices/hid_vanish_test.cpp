// Fault: a HID controller unplugged mid-read, and a malformed report. Generated reports of a
// dial controller go to a HidSource through the reader thread and eventfd the daemon uses
// (a scripted reader in place of hidapi); the unplug is the reader's DeviceGone. Every report
// read before it is delivered with the time it was read, the source says it is gone (the
// daemon then drops it and waits for it to come back), and nothing throws.
#include <gtest/gtest.h>
#include <poll.h>

#include <random>

#include "control/util/monotonic_clock.h"
#include "inputd/hid_source.h"
#include "knob_box_descriptor.h"
#include "scripted_report_reader.h"

namespace hatchlight::inputd {
namespace {

int detents(const std::vector<mapping::TimedInput>& inputs) {
  int total = 0;
  for (const mapping::TimedInput& input : inputs) total += input.event.detents;
  return total;
}

// What the daemon's loop does: wait on the source's fd, then read what is pending.
std::vector<mapping::TimedInput> wait_and_read(HidSource& source) {
  pollfd entry{source.fds().at(0), POLLIN, 0};
  EXPECT_EQ(poll(&entry, 1, 10'000), 1) << "no wakeup in 10 s";
  return source.on_readable(0);
}

TEST(HidVanish, UnpluggedMidReadDeliversWhatWasReadThenReportsGone) {
  auto script = std::make_shared<hid::ReportScript>();
  HidSource source(std::make_unique<hid::ScriptedReportReader>(script), "/dev/hidraw-test",
                   hid::parse_report_descriptor(hid::kKnobBox),
                   {{.usage = hid::kDial, .input = "knob0"}});
  // A visitor's turns: dial deltas of 1..5 either way, one Turn input per report.
  std::mt19937 rng(7);
  auto turn = [&] {
    const int delta = std::uniform_int_distribution<int>(1, 5)(rng) * (rng() % 2 ? 1 : -1);
    script->push(std::vector<std::uint8_t>{0x00, std::uint8_t(std::int8_t(delta)), 128});
    return delta;
  };

  const auto before = static_cast<std::int64_t>(control::monotonic_ns());
  int sent = 0;
  for (int i = 0; i < 40; ++i) sent += turn();
  std::vector<mapping::TimedInput> turned;
  while (turned.size() < 40 && !source.gone()) {
    for (mapping::TimedInput& input : wait_and_read(source)) turned.push_back(std::move(input));
  }
  EXPECT_EQ(detents(turned), sent);
  EXPECT_FALSE(source.gone());
  for (const mapping::TimedInput& input : turned)
    EXPECT_GE(input.t_ns, before) << "inputs carry the time their report was read";

  int queued = 0;
  for (int i = 0; i < 3; ++i) queued += turn();
  script->push(hid::DeviceGone{"disconnected"});  // pulled out right after three reports
  std::vector<mapping::TimedInput> last;
  while (!source.gone()) {
    for (mapping::TimedInput& input : wait_and_read(source)) last.push_back(std::move(input));
  }
  EXPECT_EQ(detents(last), queued);
  EXPECT_TRUE(source.on_readable(3).empty())
      << "a vanished device reads nothing, and does not throw";
}

TEST(HidVanish, AMalformedReportIsSkippedAndTheNextOnesStillCount) {
  auto script = std::make_shared<hid::ReportScript>();
  HidSource source(std::make_unique<hid::ScriptedReportReader>(script), "/dev/hidraw-test",
                   hid::parse_report_descriptor(hid::kKnobBox),
                   {{.usage = hid::kDial, .input = "knob0"}});
  script->push(std::vector<std::uint8_t>{0x00, 0x02, 0});
  script->push(std::vector<std::uint8_t>{0x00});  // shorter than the report's layout
  script->push(std::vector<std::uint8_t>{0x00, 0x03, 0});
  script->push(hid::DeviceGone{"disconnected"});
  int total = 0;
  while (!source.gone()) total += detents(wait_and_read(source));
  EXPECT_EQ(total, 5);
}

}  // namespace
}  // namespace hatchlight::inputd
