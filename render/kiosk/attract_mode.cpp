#include "kiosk/attract_mode.h"

#include <algorithm>
#include <cmath>

namespace hatchlight::app {
namespace {

double wrap_degrees(double degrees) {
  double wrapped = std::fmod(degrees, 360.0);
  if (wrapped < 0.0) wrapped += 360.0;
  return wrapped >= 360.0 ? 0.0 : wrapped;  // fmod of a tiny negative can round up to 360
}

uint64_t minutes_ns(double minutes) { return static_cast<uint64_t>(minutes * 60.0 * 1e9); }

// Rounded up: waking a little late is fine, waking early only to sleep again is not.
int ms_until(uint64_t due_ns, uint64_t now_ns) {
  if (now_ns >= due_ns) return 0;
  uint64_t wait_ms = (due_ns - now_ns + 999999) / 1000000;
  return int(std::min<uint64_t>(wait_ms, 1u << 30));
}

}  // namespace

AttractMode::AttractMode(AttractSettings settings, uint64_t now_ns)
    : settings_(std::move(settings)), last_input_ns_(now_ns) {
  next_scene_ns_ = first_scene_change_ns();
}

uint64_t AttractMode::idle_ns() const { return minutes_ns(settings_.idle_minutes); }

uint64_t AttractMode::first_scene_change_ns() const {
  return last_input_ns_ + idle_ns() + minutes_ns(settings_.dwell_minutes);
}

void AttractMode::set_settings(AttractSettings settings, uint64_t now_ns) {
  if (drift_ && settings.enabled()) {
    // Keep the light where it is; the new speed applies from now.
    drift_ = Drift{now_ns,
                   wrap_degrees(drift_->start_deg + settings_.azimuth_deg_per_s *
                                                        double(now_ns - drift_->start_ns) / 1e9)};
  } else {
    drift_.reset();
  }
  settings_ = std::move(settings);
  // The shown scene gets a whole new dwell, from now or from when the exhibit is idle.
  next_scene_ns_ =
      std::max(now_ns, last_input_ns_ + idle_ns()) + minutes_ns(settings_.dwell_minutes);
}

void AttractMode::on_input(uint64_t now_ns) {
  last_input_ns_ = now_ns;
  drift_.reset();
  next_scene_ns_ = first_scene_change_ns();
}

std::optional<std::string> AttractMode::scene_due(uint64_t now_ns, const std::string& shown) {
  if (!settings_.rotates() || now_ns < next_scene_ns_) return std::nullopt;
  next_scene_ns_ = now_ns + minutes_ns(settings_.dwell_minutes);
  const std::vector<std::string>& scenes = settings_.scenes;
  auto at = std::find(scenes.begin(), scenes.end(), shown);
  const std::string& next =
      at == scenes.end() || at + 1 == scenes.end() ? scenes.front() : *(at + 1);
  if (next == shown) return std::nullopt;  // one scene in the list, and it is shown
  return next;
}

std::optional<double> AttractMode::azimuth_at(uint64_t now_ns, double current_deg) {
  if (!settings_.enabled()) return std::nullopt;
  if (!drift_) {
    if (now_ns < last_input_ns_ + idle_ns()) return std::nullopt;
    drift_ = Drift{now_ns, wrap_degrees(current_deg)};
  }
  double seconds = double(now_ns - drift_->start_ns) / 1e9;
  return wrap_degrees(drift_->start_deg + settings_.azimuth_deg_per_s * seconds);
}

int AttractMode::timeout_ms(uint64_t now_ns) const {
  int timeout = -1;
  if (settings_.enabled()) {
    timeout = drift_ ? kStepMs : ms_until(last_input_ns_ + idle_ns(), now_ns);
  }
  if (settings_.rotates()) {
    const int scene_ms = ms_until(next_scene_ns_, now_ns);
    timeout = timeout < 0 ? scene_ms : std::min(timeout, scene_ms);
  }
  return timeout;
}

}  // namespace hatchlight::app
