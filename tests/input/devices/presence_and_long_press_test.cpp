#include <gtest/gtest.h>

#include "hotplug/presence_reporter.h"
#include "inputd/long_press_detector.h"

namespace hatchlight {
namespace {

using hotplug::PresenceChange;
using mapping::InputEvent;

TEST(PresenceReporter, AbsentOnceThenArrivalAndUnplugOnce) {
  hotplug::PresenceReporter reporter;
  EXPECT_EQ(reporter.observe("hid.dial", false), PresenceChange::absent);
  for (int rescan = 0; rescan < 100; ++rescan)
    EXPECT_EQ(reporter.observe("hid.dial", false), std::nullopt);
  EXPECT_EQ(reporter.observe("hid.dial", true), PresenceChange::appeared);
  EXPECT_EQ(reporter.observe("hid.dial", true), std::nullopt);
  EXPECT_EQ(reporter.observe("hid.dial", false), PresenceChange::unplugged);
  EXPECT_EQ(reporter.observe("hid.dial", false), std::nullopt);
  EXPECT_EQ(reporter.observe("gpio.knob0", true), PresenceChange::appeared)
      << "devices are tracked apart";
}

TEST(LongPressDetector, HeldPastTheTimeAddsOneLongPress) {
  inputd::LongPressDetector detector(800);
  detector.observe({100, InputEvent{.input = "button0", .kind = InputEvent::Kind::Press}});
  EXPECT_EQ(detector.next_deadline_ns(), 900);
  EXPECT_TRUE(detector.advance_to(899).empty());
  const auto fired = detector.advance_to(1000);
  ASSERT_EQ(fired.size(), 1u);
  EXPECT_EQ(fired[0], (mapping::TimedInput{900, InputEvent{.input = "button0",
                                                           .kind = InputEvent::Kind::LongPress}}));
  EXPECT_TRUE(detector.advance_to(5000).empty());
  EXPECT_FALSE(detector.next_deadline_ns());
}

TEST(LongPressDetector, ShortPressAndTurnsAddNothing) {
  inputd::LongPressDetector detector(800);
  detector.observe({100, InputEvent{.input = "button0", .kind = InputEvent::Kind::Press}});
  detector.observe(
      {300, InputEvent{.input = "knob0", .kind = InputEvent::Kind::Turn, .detents = 1}});
  detector.observe({400, InputEvent{.input = "button0", .kind = InputEvent::Kind::Release}});
  EXPECT_TRUE(detector.advance_to(10'000).empty());
}

}  // namespace
}  // namespace hatchlight
