#pragma once
// Whether the kiosk's display is on: the opening hours ([schedule]) say so, or, until the
// schedule's next change, a technician's `ctl set power=on|off`. Without a schedule it is
// always on (unless switched off by hand). Pure logic on wall-clock time points that the kiosk
// loop's clock gives (tests inject theirs).
#include <chrono>
#include <optional>
#include <string_view>

#include "kiosk/opening_hours.h"

namespace hatchlight::app {

enum class PowerSource { Always, Schedule, Override };
std::string_view power_source_name(PowerSource source);  // "always", "schedule", "override"

// The schedule is looked at afresh at least this often even when its next change is far off:
// a clock that NTP sets after boot (a kiosk board without a real-time clock starts in 1970) is
// followed within a minute; each look costs a few hundred localtime_r calls. (The time zone is
// read once, at the first look: glibc does not re-read it; a new zone needs a restart.)
inline constexpr std::chrono::seconds kScheduleRecheckS{60};

struct Power {
  bool on = true;
  PowerSource source = PowerSource::Always;
  std::optional<std::chrono::sys_seconds> next_change;  // when `on` next flips; none: never
};

class PowerSchedule {
 public:
  explicit PowerSchedule(std::optional<OpeningHours> hours);

  // New opening hours (a reload). An override stays, until the new hours' next change.
  void set_hours(std::optional<OpeningHours> hours, std::chrono::sys_seconds now);
  // `ctl set power=`: holds until the schedule's next change after `now` (without a schedule:
  // until the next `ctl set power=`). Asking for what the schedule gives anyway ends an override.
  void set_override(bool on, std::chrono::sys_seconds now);
  // The power at `now`; an override whose scheduled change has come ends here.
  Power at(std::chrono::sys_seconds now);

 private:
  struct Override {
    bool on;
    std::optional<std::chrono::sys_seconds> until;
  };
  // The opening state at `now`, looked up again when its next change or kScheduleRecheckS
  // comes, or the clock went back.
  OpeningState scheduled(std::chrono::sys_seconds now);

  std::optional<OpeningHours> hours_;
  std::optional<Override> override_;
  struct Looked {
    std::chrono::sys_seconds at;
    OpeningState state;
  };
  std::optional<Looked> looked_;
};

// Milliseconds until the kiosk loop should look at the power again: its next change, at most
// kScheduleRecheckS away, rounded up so that the loop wakes after the change, not just before.
int power_timeout_ms(const Power& power, std::chrono::system_clock::time_point now);

}  // namespace hatchlight::app
