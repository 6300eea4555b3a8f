#include "gpio/rotary_acceleration.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hatchlight::gpio {
namespace {

TEST(RotaryAcceleration, SlowStepsHaveUnitGainAndFastOnesTheMaximum) {
  const AccelerationConfig config;
  EXPECT_DOUBLE_EQ(acceleration_gain(config, config.slow_interval_ns), 1.0);
  EXPECT_DOUBLE_EQ(acceleration_gain(config, 10 * config.slow_interval_ns), 1.0);
  EXPECT_DOUBLE_EQ(acceleration_gain(config, config.fast_interval_ns), config.max_gain);
  EXPECT_DOUBLE_EQ(acceleration_gain(config, 1), config.max_gain);
}

TEST(RotaryAcceleration, GainRisesMonotonicallyWithSpeed) {
  const AccelerationConfig config;
  double previous = 1.0;
  for (std::int64_t interval = config.slow_interval_ns; interval >= config.fast_interval_ns;
       interval -= 1'000'000) {
    const double gain = acceleration_gain(config, interval);
    EXPECT_GE(gain, previous) << interval;
    previous = gain;
  }
}

TEST(RotaryAcceleration, ExponentShapesTheCurve) {
  AccelerationConfig linear;
  linear.curve_exponent = 1.0;
  AccelerationConfig quadratic;
  quadratic.curve_exponent = 2.0;
  // Halfway in step rate between 10/s and 100/s is 55/s.
  const std::int64_t interval = static_cast<std::int64_t>(1e9 / 55.0);
  EXPECT_NEAR(acceleration_gain(linear, interval), 1.0 + 7.0 * 0.5, 1e-6);
  EXPECT_NEAR(acceleration_gain(quadratic, interval), 1.0 + 7.0 * 0.25, 1e-6);
}

TEST(RotaryAcceleration, RejectsInconsistentConfig) {
  AccelerationConfig config;
  config.fast_interval_ns = config.slow_interval_ns;
  EXPECT_THROW(validate(config), std::invalid_argument);
  config = {};
  config.max_gain = 0.5;
  EXPECT_THROW(validate(config), std::invalid_argument);
  EXPECT_NO_THROW(validate(AccelerationConfig{}));
}

}  // namespace
}  // namespace hatchlight::gpio
