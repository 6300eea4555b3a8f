#include "kiosk/opening_hours.h"

#include <time.h>

#include <algorithm>
#include <charconv>

#include <spdlog/fmt/fmt.h>

namespace hatchlight::app {
namespace {

using std::chrono::days;
using std::chrono::minutes;
using std::chrono::seconds;
using std::chrono::sys_days;
using std::chrono::sys_seconds;

// How far opening_state() looks for the next change: a year of closures and the week after
// them. A schedule with no opening in that long (every day closed by date) reports none.
constexpr int kOpeningLookaheadDays = 400;
constexpr int kMinutesPerDay = 24 * 60;

std::tm local_tm(sys_seconds at) {
  const time_t t = at.time_since_epoch().count();
  std::tm local{};
  localtime_r(&t, &local);
  return local;
}

seconds utc_offset(sys_seconds at) { return seconds{local_tm(at).tm_gmtoff}; }

sys_days local_date(sys_seconds at) {
  const std::tm local = local_tm(at);
  return sys_days{std::chrono::year{local.tm_year + 1900} / (local.tm_mon + 1) / local.tm_mday};
}

// The instant when local wall-clock time reads `date` + `minute` (see the header for times
// that a clock change skips or repeats). Zone offsets come from a day either side: a zone
// changes its offset at most once in two days.
sys_seconds instant_of(sys_days date, int minute) {
  const sys_seconds wall = date + minutes{minute};  // the wall time as if it were UTC
  const seconds earlier = utc_offset(wall - days{1}), later = utc_offset(wall + days{1});
  std::optional<sys_seconds> first;
  for (const seconds offset : {earlier, later}) {
    const sys_seconds candidate = wall - offset;
    if (utc_offset(candidate) == offset && (!first || candidate < *first)) first = candidate;
  }
  if (first) return *first;
  // Skipped: the clocks jump past this wall time between `wall - later` and `wall - earlier`;
  // the answer is the jump, found by halving (offset(low) is the old one throughout).
  sys_seconds low = wall - std::max(earlier, later), high = wall - std::min(earlier, later);
  const seconds old_offset = utc_offset(low);
  while (high - low > seconds{1}) {
    const sys_seconds middle = low + (high - low) / 2;
    (utc_offset(middle) == old_offset ? low : high) = middle;
  }
  return high;
}

std::optional<int> parse_two_digits(std::string_view text) {
  int value = 0;
  if (text.size() != 2 || text[0] < '0' || text[0] > '9') return std::nullopt;
  auto [end, error] = std::from_chars(text.data(), text.data() + 2, value);
  if (error != std::errc() || end != text.data() + 2) return std::nullopt;
  return value;
}

// "HH:MM" as minutes after midnight, 00:00…24:00.
std::optional<int> parse_time_of_day(std::string_view text) {
  if (text.size() != 5 || text[2] != ':') return std::nullopt;
  const std::optional<int> hours = parse_two_digits(text.substr(0, 2));
  const std::optional<int> mins = parse_two_digits(text.substr(3, 2));
  if (!hours || !mins || *mins > 59 || *hours > 24) return std::nullopt;
  const int minute = *hours * 60 + *mins;
  if (minute > kMinutesPerDay) return std::nullopt;
  return minute;
}

}  // namespace

std::optional<OpeningSpan> parse_opening_span(std::string_view text) {
  if (text.size() != 11 || text[5] != '-') return std::nullopt;
  const std::optional<int> open = parse_time_of_day(text.substr(0, 5));
  const std::optional<int> close = parse_time_of_day(text.substr(6, 5));
  if (!open || !close || *open == kMinutesPerDay || *open == *close) {
    return std::nullopt;
  }
  return OpeningSpan{*open, *close};
}

std::optional<std::chrono::year_month_day> parse_local_date(std::string_view text) {
  if (text.size() != 10 || text[4] != '-' || text[7] != '-') return std::nullopt;
  int year = 0;
  auto [end, error] = std::from_chars(text.data(), text.data() + 4, year);
  const std::optional<int> month = parse_two_digits(text.substr(5, 2));
  const std::optional<int> day = parse_two_digits(text.substr(8, 2));
  if (error != std::errc() || end != text.data() + 4 || !month || !day) return std::nullopt;
  const std::chrono::year_month_day date{std::chrono::year{year}, std::chrono::month(*month),
                                         std::chrono::day(*day)};
  if (!date.ok()) return std::nullopt;
  return date;
}

OpeningState opening_state(const OpeningHours& hours, sys_seconds at) {
  // Every span that opens from the day before `at`'s date on, in order of opening; merged as
  // they come. A span opened two days before has closed by then (a span is at most a day).
  std::optional<sys_seconds> open_until;  // the end of the merged span holding `at`
  const sys_days first_day = local_date(at) - days{1};
  for (int d = 0; d < kOpeningLookaheadDays; ++d) {
    const sys_days day = first_day + days{d};
    if (std::find(hours.closed.begin(), hours.closed.end(), std::chrono::year_month_day{day}) !=
        hours.closed.end()) {
      continue;
    }
    std::vector<OpeningSpan> spans =
        hours.week[std::chrono::weekday{day}.iso_encoding() - 1];  // Monday = 1
    std::sort(spans.begin(), spans.end(),
              [](const OpeningSpan& a, const OpeningSpan& b) { return a.open_min < b.open_min; });
    for (const OpeningSpan& span : spans) {
      const sys_seconds opens = instant_of(day, span.open_min);
      const sys_seconds closes =
          instant_of(span.close_min > span.open_min ? day : day + days{1}, span.close_min);
      if (closes <= opens) continue;  // inside a skipped hour: not open that night
      if (open_until) {
        if (opens > *open_until) return {true, *open_until};
        open_until = std::max(*open_until, closes);
      } else if (opens > at) {
        return {false, opens};
      } else if (closes > at) {
        open_until = closes;
      }
    }
  }
  return {open_until.has_value(), std::nullopt};
}

std::string format_local_time(sys_seconds at) {
  const std::tm local = local_tm(at);
  const long offset_min = local.tm_gmtoff / 60;
  const long magnitude = offset_min < 0 ? -offset_min : offset_min;
  return fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}{}{:02}:{:02}", local.tm_year + 1900,
                     local.tm_mon + 1, local.tm_mday, local.tm_hour, local.tm_min, local.tm_sec,
                     offset_min < 0 ? '-' : '+', magnitude / 60, magnitude % 60);
}

}  // namespace hatchlight::app
