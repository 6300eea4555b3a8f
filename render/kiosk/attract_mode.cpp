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

}  // namespace

AttractMode::AttractMode(AttractSettings settings, uint64_t now_ns)
    : settings_(settings), last_input_ns_(now_ns) {}

uint64_t AttractMode::idle_ns() const {
  return static_cast<uint64_t>(settings_.idle_minutes * 60.0 * 1e9);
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
  settings_ = settings;
}

void AttractMode::on_input(uint64_t now_ns) {
  last_input_ns_ = now_ns;
  drift_.reset();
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
  if (!settings_.enabled()) return -1;
  if (drift_) return kStepMs;
  uint64_t due_ns = last_input_ns_ + idle_ns();
  if (now_ns >= due_ns) return 0;
  // Round up: waking a little late is fine, waking early only to sleep again is not.
  uint64_t wait_ms = (due_ns - now_ns + 999999) / 1000000;
  return int(std::min<uint64_t>(wait_ms, 1u << 30));
}

}  // namespace hatchlight::app
