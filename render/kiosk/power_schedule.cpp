#include "kiosk/power_schedule.h"

#include <algorithm>

namespace hatchlight::app {

using std::chrono::sys_seconds;

std::string_view power_source_name(PowerSource source) {
  switch (source) {
    case PowerSource::Always:
      return "always";
    case PowerSource::Schedule:
      return "schedule";
    case PowerSource::Override:
      return "override";
  }
  return "?";
}

PowerSchedule::PowerSchedule(std::optional<OpeningHours> hours) : hours_(std::move(hours)) {}

void PowerSchedule::set_hours(std::optional<OpeningHours> hours, sys_seconds now) {
  hours_ = std::move(hours);
  looked_.reset();
  if (override_) set_override(override_->on, now);
}

OpeningState PowerSchedule::scheduled(sys_seconds now) {
  if (!hours_) return {true, std::nullopt};
  const bool fresh = looked_ && now >= looked_->at && now < looked_->at + kScheduleRecheckS &&
                     (!looked_->state.next_change || now < *looked_->state.next_change);
  if (!fresh) looked_ = Looked{now, opening_state(*hours_, now)};
  return looked_->state;
}

void PowerSchedule::set_override(bool on, sys_seconds now) {
  const OpeningState state = scheduled(now);
  if (on == state.open) {
    override_.reset();
  } else {
    override_ = Override{on, state.next_change};
  }
}

Power PowerSchedule::at(sys_seconds now) {
  if (override_ && override_->until && now >= *override_->until) override_.reset();
  if (!override_) {
    const OpeningState state = scheduled(now);
    return {state.open, hours_ ? PowerSource::Schedule : PowerSource::Always, state.next_change};
  }
  // The power next flips when the override ends into the other state, else at the schedule's
  // change after that.
  std::optional<sys_seconds> next_change = override_->until;
  if (next_change) {
    const OpeningState then = opening_state(*hours_, *next_change);
    if (then.open == override_->on) next_change = then.next_change;
  }
  return {override_->on, PowerSource::Override, next_change};
}

int power_timeout_ms(const Power& power, std::chrono::system_clock::time_point now) {
  using std::chrono::milliseconds;
  milliseconds wait = kScheduleRecheckS;
  if (power.next_change) {
    wait = std::clamp(std::chrono::ceil<milliseconds>(*power.next_change - now), milliseconds{0},
                      milliseconds{kScheduleRecheckS});
  }
  return int(wait.count());
}

}  // namespace hatchlight::app
