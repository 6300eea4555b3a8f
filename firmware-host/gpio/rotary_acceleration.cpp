#include "gpio/rotary_acceleration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hatchlight::gpio {

void validate(const AccelerationConfig& config) {
  if (!(config.fast_interval_ns > 0 && config.fast_interval_ns < config.slow_interval_ns)) {
    throw std::invalid_argument("acceleration: need 0 < fast_interval_ns < slow_interval_ns");
  }
  if (!(config.max_gain >= 1.0)) throw std::invalid_argument("acceleration: max_gain must be >= 1");
  if (!(config.curve_exponent > 0.0)) {
    throw std::invalid_argument("acceleration: curve_exponent must be > 0");
  }
}

double acceleration_gain(const AccelerationConfig& config, std::int64_t interval_ns) {
  if (interval_ns >= config.slow_interval_ns) return 1.0;
  if (interval_ns <= config.fast_interval_ns) return config.max_gain;
  // Interpolate in step rate (1/interval), which is what the hand feels as speed.
  const double rate = 1.0 / static_cast<double>(interval_ns);
  const double slow_rate = 1.0 / static_cast<double>(config.slow_interval_ns);
  const double fast_rate = 1.0 / static_cast<double>(config.fast_interval_ns);
  const double fraction = std::clamp((rate - slow_rate) / (fast_rate - slow_rate), 0.0, 1.0);
  return 1.0 + (config.max_gain - 1.0) * std::pow(fraction, config.curve_exponent);
}

}  // namespace hatchlight::gpio
