#pragma once
// Acceleration for fast turns: a pure function of the interval between two steps.
// Slow turns move one unit per detent (fine control); a fast spin covers the range
// quickly. The gain rises from 1 at `slow_interval_ns` to `max_gain` at
// `fast_interval_ns`, along (step rate fraction)^`curve_exponent`.
#include <cstdint>

namespace hatchlight::gpio {

struct AccelerationConfig {
  std::int64_t slow_interval_ns = 100'000'000;  // 10 detents/s and slower: gain 1
  std::int64_t fast_interval_ns = 10'000'000;   // 100 detents/s and faster: max gain
  double max_gain = 8.0;
  double curve_exponent = 2.0;  // > 1 keeps moderate speeds near 1
};

// Throws std::invalid_argument unless 0 < fast < slow, max_gain >= 1 and exponent > 0.
void validate(const AccelerationConfig& config);

// Gain for a step that came `interval_ns` after the previous one (use a large value,
// or any value >= slow_interval_ns, for the first step of a turn).
double acceleration_gain(const AccelerationConfig& config, std::int64_t interval_ns);

}  // namespace hatchlight::gpio
