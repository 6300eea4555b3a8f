#include "kiosk/power_schedule.h"

#include <gtest/gtest.h>

#include "time_zone_test_support.h"

namespace hatchlight::app {
namespace {

using namespace std::chrono;
using namespace std::chrono_literals;

// The tests give the schedule their own time points: the injected clock.
class PowerScheduleTest : public TimeZoneTest {
 protected:
  void SetUp() override { use_zone("UTC0"); }  // local time = UTC: the times below read as written
};

// Monday 5 January 2026 at `time_of_day`, or `days_later`.
sys_seconds monday(minutes time_of_day, int days_later = 0) {
  return sys_days{2026y / 1 / 5} + days{days_later} + time_of_day;
}

// Open every day 10:00 to 18:00.
OpeningHours daily_ten_to_six() {
  OpeningHours hours;
  hours.week.fill({{10 * 60, 18 * 60}});
  return hours;
}

TEST_F(PowerScheduleTest, WithoutASchedulePowerIsAlwaysOnUntilSwitchedOff) {
  PowerSchedule power(std::nullopt);
  Power now = power.at(monday(3h));
  EXPECT_TRUE(now.on);
  EXPECT_EQ(now.source, PowerSource::Always);
  EXPECT_EQ(now.next_change, std::nullopt);
  power.set_override(false, monday(3h));
  now = power.at(monday(12h, 30));
  EXPECT_FALSE(now.on);  // nothing scheduled ends it
  EXPECT_EQ(now.source, PowerSource::Override);
  power.set_override(true, monday(12h, 30));
  EXPECT_EQ(power.at(monday(12h, 30)).source, PowerSource::Always);
}

TEST_F(PowerScheduleTest, TheScheduleTurnsThePowerOffAndOnAtItsTimes) {
  PowerSchedule power(daily_ten_to_six());
  Power now = power.at(monday(9h + 59min));
  EXPECT_FALSE(now.on);
  EXPECT_EQ(now.source, PowerSource::Schedule);
  EXPECT_EQ(now.next_change, monday(10h));
  now = power.at(monday(10h));
  EXPECT_TRUE(now.on);
  EXPECT_EQ(now.next_change, monday(18h));
  now = power.at(monday(18h));
  EXPECT_FALSE(now.on);
  EXPECT_EQ(now.next_change, monday(10h, 1));
  // The clock set back (NTP after boot): the state follows at once.
  EXPECT_TRUE(power.at(monday(12h)).on);
}

TEST_F(PowerScheduleTest, AnOverrideHoldsUntilTheNextScheduledChange) {
  PowerSchedule power(daily_ten_to_six());
  power.set_override(false, monday(12h));
  Power now = power.at(monday(12h));
  EXPECT_FALSE(now.on);
  EXPECT_EQ(now.source, PowerSource::Override);
  // At 18:00 the override ends into closing time: the power next comes on at tomorrow's opening.
  EXPECT_EQ(now.next_change, monday(10h, 1));
  now = power.at(monday(18h));
  EXPECT_FALSE(now.on);
  EXPECT_EQ(now.source, PowerSource::Schedule);
  EXPECT_TRUE(power.at(monday(10h, 1)).on);

  // Switched on after closing: on through the night, the schedule's again from the opening.
  power.set_override(true, monday(20h, 1));
  now = power.at(monday(23h, 1));
  EXPECT_TRUE(now.on);
  EXPECT_EQ(now.source, PowerSource::Override);
  EXPECT_EQ(now.next_change, monday(18h, 2));
  now = power.at(monday(10h, 2));
  EXPECT_TRUE(now.on);
  EXPECT_EQ(now.source, PowerSource::Schedule);
}

TEST_F(PowerScheduleTest, AskingForWhatTheScheduleGivesEndsAnOverride) {
  PowerSchedule power(daily_ten_to_six());
  power.set_override(false, monday(12h));
  power.set_override(true, monday(13h));
  const Power now = power.at(monday(13h));
  EXPECT_TRUE(now.on);
  EXPECT_EQ(now.source, PowerSource::Schedule);
}

TEST_F(PowerScheduleTest, NewHoursKeepAnOverrideUntilTheirOwnNextChange) {
  PowerSchedule power(daily_ten_to_six());
  power.set_override(false, monday(12h));
  OpeningHours later = daily_ten_to_six();
  later.week.fill({{10 * 60, 20 * 60}});
  power.set_hours(later, monday(13h));
  EXPECT_FALSE(power.at(monday(19h)).on);  // the new close is 20:00
  EXPECT_EQ(power.at(monday(19h)).source, PowerSource::Override);
  EXPECT_EQ(power.at(monday(20h)).source, PowerSource::Schedule);
  power.set_hours(std::nullopt, monday(21h));  // [schedule] removed: always on
  EXPECT_TRUE(power.at(monday(22h)).on);
  EXPECT_EQ(power.at(monday(22h)).source, PowerSource::Always);
}

TEST_F(PowerScheduleTest, TheLoopWakesForTheNextChangeAndAtLeastEveryMinute) {
  const system_clock::time_point now = monday(9h + 59min) + 250ms;
  EXPECT_EQ(power_timeout_ms({false, PowerSource::Schedule, monday(10h)}, now), 59'750);
  EXPECT_EQ(power_timeout_ms({false, PowerSource::Schedule, monday(11h)}, now), 60'000);
  EXPECT_EQ(power_timeout_ms({true, PowerSource::Always, std::nullopt}, now), 60'000);
  EXPECT_EQ(power_timeout_ms({false, PowerSource::Schedule, monday(9h)}, now), 0);
}

}  // namespace
}  // namespace hatchlight::app
