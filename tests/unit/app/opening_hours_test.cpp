#include "kiosk/opening_hours.h"

#include <gtest/gtest.h>

#include "time_zone_test_support.h"

namespace hatchlight::app {
namespace {

using namespace std::chrono;
using namespace std::chrono_literals;

// Central European time as a POSIX rule (no tzdata needed): CET, and CEST from the last Sunday
// of March 02:00 to the last Sunday of October 03:00. In 2026: 29 March and 25 October.
constexpr const char* kBerlin = "CET-1CEST,M3.5.0,M10.5.0/3";

class OpeningHoursTest : public TimeZoneTest {
 protected:
  void SetUp() override { use_zone(kBerlin); }
};

// An instant written in UTC, so the expectations do not depend on the code under test.
sys_seconds utc(year_month_day date, minutes time_of_day) { return sys_days{date} + time_of_day; }

OpeningHours week_of(int iso_day, std::vector<OpeningSpan> spans) {
  OpeningHours hours;
  hours.week[iso_day - 1] = std::move(spans);
  return hours;
}

constexpr int kMonday = 1, kFriday = 5, kSaturday = 6, kSunday = 7;

TEST_F(OpeningHoursTest, ASpanWithinADayOpensAndClosesAtItsTimes) {
  const OpeningHours hours = week_of(kMonday, {{10 * 60, 18 * 60}});
  // Monday 23 March 2026, CET (UTC+1).
  OpeningState state = opening_state(hours, utc(2026y / 3 / 23, 8h + 59min));
  EXPECT_FALSE(state.open);
  EXPECT_EQ(state.next_change, utc(2026y / 3 / 23, 9h));
  state = opening_state(hours, utc(2026y / 3 / 23, 9h));
  EXPECT_TRUE(state.open);
  EXPECT_EQ(state.next_change, utc(2026y / 3 / 23, 17h));
  state = opening_state(hours, utc(2026y / 3 / 23, 17h));
  EXPECT_FALSE(state.open);
  // The next Monday is in summer time (UTC+2): 10:00 local is 08:00 UTC.
  EXPECT_EQ(state.next_change, utc(2026y / 3 / 30, 8h));
}

TEST_F(OpeningHoursTest, ASpanPastMidnightEndsTheNextDay) {
  const OpeningHours hours = week_of(kFriday, {{22 * 60, 2 * 60}});
  // Friday 9 January 2026 23:00 CET and Saturday 01:00 CET are open; it ends Saturday 02:00.
  EXPECT_TRUE(opening_state(hours, utc(2026y / 1 / 9, 22h)).open);
  const OpeningState late = opening_state(hours, utc(2026y / 1 / 10, 0h));
  EXPECT_TRUE(late.open);
  EXPECT_EQ(late.next_change, utc(2026y / 1 / 10, 1h));
  const OpeningState after = opening_state(hours, utc(2026y / 1 / 10, 1h));
  EXPECT_FALSE(after.open);
  EXPECT_EQ(after.next_change, utc(2026y / 1 / 16, 21h));
  // "22:00-00:00" is the same as "22:00-24:00".
  EXPECT_EQ(opening_state(week_of(kFriday, {{22 * 60, 0}}), utc(2026y / 1 / 9, 22h)).next_change,
            utc(2026y / 1 / 9, 23h));
}

TEST_F(OpeningHoursTest, SpansThatTouchOrOverlapAreOne) {
  OpeningHours hours = week_of(kMonday, {{14 * 60, 18 * 60}, {10 * 60, 14 * 60}, {22 * 60, 1440}});
  hours.week[1] = {{0, 3 * 60}, {2 * 60, 4 * 60}};  // Tuesday
  EXPECT_EQ(opening_state(hours, utc(2026y / 1 / 5, 10h)).next_change, utc(2026y / 1 / 5, 17h));
  // Monday 22:00 to Tuesday 04:00 without a break.
  EXPECT_EQ(opening_state(hours, utc(2026y / 1 / 5, 21h)).next_change, utc(2026y / 1 / 6, 3h));
}

TEST_F(OpeningHoursTest, AClosureCancelsTheSpansOpeningThatDay) {
  OpeningHours hours = week_of(kMonday, {{10 * 60, 18 * 60}});
  hours.week[kSunday - 1] = {{20 * 60, 2 * 60}};
  hours.closed = {2026y / 3 / 23};
  const OpeningState closed = opening_state(hours, utc(2026y / 3 / 23, 11h));
  EXPECT_FALSE(closed.open);
  EXPECT_EQ(closed.next_change, utc(2026y / 3 / 29, 18h));  // Sunday 20:00, now CEST
  // Sunday evening's span still runs into the closed Monday, to its close.
  const OpeningState eve = opening_state(hours, utc(2026y / 3 / 23, 0h));
  EXPECT_TRUE(eve.open);
  EXPECT_EQ(eve.next_change, utc(2026y / 3 / 23, 1h));
}

TEST_F(OpeningHoursTest, SpringForwardSkipsAnHourOfASpan) {
  // 29 March 2026: at 02:00 CET (01:00 UTC) the clocks go to 03:00 CEST.
  const OpeningState night =
      opening_state(week_of(kSunday, {{90, 210}}), utc(2026y / 3 / 29, 0h + 45min));
  EXPECT_TRUE(night.open);                                        // 01:45 CET
  EXPECT_EQ(night.next_change, utc(2026y / 3 / 29, 1h + 30min));  // 03:30 CEST: one hour open
  // Opening at a skipped time: at the skip.
  const OpeningState before =
      opening_state(week_of(kSunday, {{150, 300}}), utc(2026y / 3 / 29, 0h));
  EXPECT_FALSE(before.open);
  EXPECT_EQ(before.next_change, utc(2026y / 3 / 29, 1h));
  // A span wholly inside the skipped hour does not open that night, and does a week later.
  const OpeningState skipped =
      opening_state(week_of(kSunday, {{135, 165}}), utc(2026y / 3 / 29, 0h));
  EXPECT_FALSE(skipped.open);
  EXPECT_EQ(skipped.next_change, utc(2026y / 4 / 5, 0h + 15min));
}

TEST_F(OpeningHoursTest, FallBackClosesAtTheFirstOfATwiceHappeningTime) {
  // 25 October 2026: at 03:00 CEST (01:00 UTC) the clocks go back to 02:00 CET.
  const OpeningHours hours = week_of(kSunday, {{0, 150}});
  const OpeningState open = opening_state(hours, utc(2026y / 10 / 24, 23h));
  EXPECT_TRUE(open.open);
  EXPECT_EQ(open.next_change, utc(2026y / 10 / 25, 0h + 30min));  // 02:30 CEST
  // 02:15 CET, the second time the clocks read 02:15: closed already.
  EXPECT_FALSE(opening_state(hours, utc(2026y / 10 / 25, 1h + 15min)).open);
  // Opening at 02:30 that night: at its first occurrence, to 04:00 CET, 2.5 h.
  const OpeningState late =
      opening_state(week_of(kSunday, {{150, 240}}), utc(2026y / 10 / 25, 0h + 30min));
  EXPECT_TRUE(late.open);
  EXPECT_EQ(late.next_change, utc(2026y / 10 / 25, 3h));
}

TEST_F(OpeningHoursTest, AlwaysOpenHasNoNextChange) {
  OpeningHours hours;
  hours.week.fill({{0, 1440}});
  const OpeningState state = opening_state(hours, utc(2026y / 6 / 1, 12h));
  EXPECT_TRUE(state.open);
  EXPECT_EQ(state.next_change, std::nullopt);
  // Every day closed by date for longer than the look-ahead: no next change either.
  OpeningHours closed = week_of(kSaturday, {{600, 660}});
  for (sys_days day = sys_days{2026y / 1 / 1}; day < sys_days{2027y / 3 / 1}; day += days{1})
    closed.closed.push_back(year_month_day{day});
  EXPECT_EQ(opening_state(closed, utc(2026y / 1 / 1, 0h)).next_change, std::nullopt);
  EXPECT_FALSE(opening_state(closed, utc(2026y / 1 / 1, 0h)).open);
}

TEST_F(OpeningHoursTest, ParsesSpansAndDates) {
  EXPECT_EQ(parse_opening_span("10:00-18:00"), (OpeningSpan{600, 1080}));
  EXPECT_EQ(parse_opening_span("22:00-02:00"), (OpeningSpan{1320, 120}));
  EXPECT_EQ(parse_opening_span("00:00-24:00"), (OpeningSpan{0, 1440}));
  for (const char* bad : {"25:00-18:00", "10:00-10:00", "10:0-18:00", "24:00-02:00", "10:60-11:00",
                          "10:00 18:00", "1O:00-18:00", "", "10:00-24:01", "+1:00-18:00"}) {
    EXPECT_EQ(parse_opening_span(bad), std::nullopt) << bad;
  }
  EXPECT_EQ(parse_local_date("2026-12-25"), 2026y / 12 / 25);
  for (const char* bad : {"2026-02-30", "2026-13-01", "26-12-25", "2026/12/25", "2026-12-5"}) {
    EXPECT_EQ(parse_local_date(bad), std::nullopt) << bad;
  }
}

TEST_F(OpeningHoursTest, FormatsLocalTimeWithItsOffset) {
  EXPECT_EQ(format_local_time(utc(2026y / 3 / 29, 1h)), "2026-03-29T03:00:00+02:00");
  EXPECT_EQ(format_local_time(utc(2026y / 1 / 9, 21h)), "2026-01-09T22:00:00+01:00");
  use_zone("EST5EDT,M3.2.0,M11.1.0");
  EXPECT_EQ(format_local_time(utc(2026y / 1 / 9, 21h)), "2026-01-09T16:00:00-05:00");
  use_zone("IST-5:30");
  EXPECT_EQ(format_local_time(utc(2026y / 1 / 9, 21h)), "2026-01-10T02:30:00+05:30");
}

}  // namespace
}  // namespace hatchlight::app
