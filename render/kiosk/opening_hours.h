#pragma once
// Opening hours ([schedule] in hatchlight.toml): per weekday, spans of local wall-clock time
// when the exhibit is open, and dated closures. Pure logic on time points (the caller's clock,
// so tests inject one); local time is the system's zone (TZ or /etc/localtime, through
// localtime_r: GCC 12's <chrono> has no time zones).
//
// What the times mean:
//  * A span "22:00-02:00" (close not after open) runs past midnight: from 22:00 on its weekday
//    to 02:00 the next day. "24:00" is the end of the day. Spans that overlap or touch are one.
//  * A closure date cancels the spans that open on that date; a span opened the evening
//    before still runs to its close.
//  * A daylight-saving change: a time the clocks skip (02:30 on a spring-forward night in
//    Europe) is the instant they skip to (03:00 summer time), so 01:30-03:30 lasts one hour
//    that night and 02:15-02:45 does not open at all; a time that happens twice (02:30 on a
//    fall-back night) is its first occurrence, so a span ending at 02:30 ends before the
//    clocks go back.
#include <array>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace hatchlight::app {

struct OpeningSpan {
  int open_min = 0;   // minutes after local midnight, [0, 1440)
  int close_min = 0;  // [0, 1440]; not after open_min: the span ends the next day
  bool operator==(const OpeningSpan&) const = default;
};

struct OpeningHours {
  // Index 0 is Monday (ISO 8601 weekdays); an empty day is closed.
  std::array<std::vector<OpeningSpan>, 7> week;
  std::vector<std::chrono::year_month_day> closed;  // dated closures
  bool operator==(const OpeningHours&) const = default;
};

// Whether the exhibit is open at `at` and when that next changes (nullopt: never, within a
// look-ahead of kOpeningLookaheadDays).
struct OpeningState {
  bool open = false;
  std::optional<std::chrono::sys_seconds> next_change;
};
OpeningState opening_state(const OpeningHours& hours, std::chrono::sys_seconds at);

// "10:00-18:00" → {600, 1080}; nullopt when not HH:MM-HH:MM within 00:00…24:00, or open equals
// close.
std::optional<OpeningSpan> parse_opening_span(std::string_view text);
// "2026-12-25" → that date; nullopt when not YYYY-MM-DD or no such date.
std::optional<std::chrono::year_month_day> parse_local_date(std::string_view text);

// The instant as local time with its offset, ISO 8601: "2026-03-29T03:00:00+02:00".
std::string format_local_time(std::chrono::sys_seconds at);

}  // namespace hatchlight::app
