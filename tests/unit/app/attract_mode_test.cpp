#include "kiosk/attract_mode.h"

#include <gtest/gtest.h>

namespace hatchlight::app {
namespace {

constexpr uint64_t kSecond = 1000000000ull;
constexpr uint64_t kMinute = 60 * kSecond;

AttractSettings drift(double idle_minutes, double deg_per_s) {
  AttractSettings settings;
  settings.idle_minutes = idle_minutes;
  settings.azimuth_deg_per_s = deg_per_s;
  return settings;
}

AttractSettings five_minutes_at(double deg_per_s) { return drift(5.0, deg_per_s); }

TEST(AttractMode, OffWhenIdleMinutesIsZero) {
  AttractMode attract(drift(0.0, 3.0), 0);
  EXPECT_FALSE(attract.azimuth_at(60 * kMinute, 10.0).has_value());
  EXPECT_EQ(attract.timeout_ms(0), -1);
}

TEST(AttractMode, OffWhenSpeedIsZero) {
  AttractMode attract(drift(5.0, 0.0), 0);
  EXPECT_FALSE(attract.azimuth_at(60 * kMinute, 10.0).has_value());
  EXPECT_EQ(attract.timeout_ms(0), -1);
}

TEST(AttractMode, NothingBeforeTheIdleTime) {
  AttractMode attract(five_minutes_at(3.0), 0);
  EXPECT_FALSE(attract.azimuth_at(5 * kMinute - 1, 10.0).has_value());
  EXPECT_FALSE(attract.drifting());
}

TEST(AttractMode, DriftsFromWhereTheLightWasAtTheGivenSpeed) {
  AttractMode attract(five_minutes_at(3.0), 0);
  std::optional<double> first = attract.azimuth_at(5 * kMinute, 10.0);
  ASSERT_TRUE(first.has_value());
  EXPECT_DOUBLE_EQ(*first, 10.0);
  EXPECT_TRUE(attract.drifting());
  // Absolute from the drift's start: the current value passed later does not accumulate.
  EXPECT_NEAR(*attract.azimuth_at(5 * kMinute + 2 * kSecond, 999.0), 16.0, 1e-9);
  EXPECT_NEAR(*attract.azimuth_at(5 * kMinute + 10 * kSecond, 999.0), 40.0, 1e-9);
}

TEST(AttractMode, WrapsIntoZeroTo360BothWays) {
  AttractMode forward(five_minutes_at(3.0), 0);
  forward.azimuth_at(5 * kMinute, 355.0);
  EXPECT_NEAR(*forward.azimuth_at(5 * kMinute + 3 * kSecond, 0.0), 4.0, 1e-9);

  AttractMode backward(five_minutes_at(-3.0), 0);
  backward.azimuth_at(5 * kMinute, 5.0);
  double azimuth = *backward.azimuth_at(5 * kMinute + 3 * kSecond, 0.0);
  EXPECT_NEAR(azimuth, 356.0, 1e-9);
  EXPECT_GE(azimuth, 0.0);
  EXPECT_LT(azimuth, 360.0);
}

TEST(AttractMode, InputStopsTheDriftAndRestartsTheIdleClock) {
  AttractMode attract(five_minutes_at(3.0), 0);
  attract.azimuth_at(5 * kMinute, 10.0);
  ASSERT_TRUE(attract.drifting());
  attract.on_input(6 * kMinute);
  EXPECT_FALSE(attract.drifting());
  EXPECT_FALSE(attract.azimuth_at(11 * kMinute - 1, 50.0).has_value());
  // The next drift starts where the visitor left the light.
  EXPECT_DOUBLE_EQ(*attract.azimuth_at(11 * kMinute, 50.0), 50.0);
}

TEST(AttractMode, TimeoutWakesTheLoopWhenTheIdleTimeIsUpThenEveryStep) {
  AttractMode attract(five_minutes_at(3.0), 0);
  EXPECT_EQ(attract.timeout_ms(0), 5 * 60 * 1000);
  EXPECT_EQ(attract.timeout_ms(5 * kMinute - 1), 1);  // rounded up, never early
  EXPECT_EQ(attract.timeout_ms(5 * kMinute), 0);
  attract.azimuth_at(5 * kMinute, 0.0);
  EXPECT_EQ(attract.timeout_ms(5 * kMinute), AttractMode::kStepMs);
}

TEST(AttractMode, NewSpeedKeepsTheLightWhereItIs) {
  AttractMode attract(five_minutes_at(3.0), 0);
  attract.azimuth_at(5 * kMinute, 0.0);
  attract.set_settings(five_minutes_at(6.0), 5 * kMinute + 10 * kSecond);  // at 30 deg
  EXPECT_TRUE(attract.drifting());
  EXPECT_NEAR(*attract.azimuth_at(5 * kMinute + 11 * kSecond, 0.0), 36.0, 1e-9);
}

TEST(AttractMode, TurningItOffStopsTheDrift) {
  AttractMode attract(five_minutes_at(3.0), 0);
  attract.azimuth_at(5 * kMinute, 0.0);
  attract.set_settings(drift(0.0, 3.0), 6 * kMinute);
  EXPECT_FALSE(attract.drifting());
  EXPECT_FALSE(attract.azimuth_at(60 * kMinute, 0.0).has_value());
  EXPECT_EQ(attract.timeout_ms(60 * kMinute), -1);
}

TEST(AttractMode, TurningItOnCountsIdleTimeFromTheLastInput) {
  AttractMode attract(drift(0.0, 3.0), 0);
  attract.on_input(kMinute);
  attract.set_settings(five_minutes_at(3.0), 10 * kMinute);
  EXPECT_TRUE(attract.azimuth_at(10 * kMinute, 0.0).has_value());
}

// Idle after 5 min, then each scene for 2 min; the clock is the test's.
AttractSettings rotating(std::vector<std::string> scenes, double deg_per_s = 3.0) {
  AttractSettings settings = drift(5.0, deg_per_s);
  settings.scenes = std::move(scenes);
  settings.dwell_minutes = 2.0;
  return settings;
}

TEST(AttractScenes, TheShownSceneDwellsOnceIdleThenEachTakesItsTurn) {
  AttractMode attract(rotating({"a", "b", "c"}), 0);
  EXPECT_FALSE(attract.scene_due(7 * kMinute - 1, "a").has_value());  // idle 5 + dwell 2
  EXPECT_EQ(attract.scene_due(7 * kMinute, "a"), std::optional<std::string>("b"));
  EXPECT_FALSE(attract.scene_due(7 * kMinute + kSecond, "a").has_value());  // handed out once
  EXPECT_FALSE(attract.scene_due(9 * kMinute - 1, "b").has_value());
  EXPECT_EQ(attract.scene_due(9 * kMinute, "b"), std::optional<std::string>("c"));
  EXPECT_EQ(attract.scene_due(11 * kMinute, "c"), std::optional<std::string>("a"));  // wraps
}

TEST(AttractScenes, AShownSceneOutsideTheListGoesToTheFirst) {
  AttractMode attract(rotating({"a", "b"}), 0);
  EXPECT_EQ(attract.scene_due(7 * kMinute, "default"), std::optional<std::string>("a"));
}

TEST(AttractScenes, ASceneThatFailedToLoadIsFollowedByTheNextAtItsTurn) {
  AttractMode attract(rotating({"a", "broken", "c"}), 0);
  EXPECT_EQ(attract.scene_due(7 * kMinute, "a"), std::optional<std::string>("broken"));
  // "broken" did not load: "a" is still shown; its next turn comes a dwell later.
  EXPECT_FALSE(attract.scene_due(8 * kMinute, "a").has_value());
  EXPECT_EQ(attract.scene_due(9 * kMinute, "a"), std::optional<std::string>("broken"));
}

TEST(AttractScenes, InputStopsTheRotationAndTheShownSceneStays) {
  AttractMode attract(rotating({"a", "b"}), 0);
  ASSERT_TRUE(attract.scene_due(7 * kMinute, "a").has_value());
  attract.on_input(8 * kMinute);
  EXPECT_FALSE(attract.scene_due(14 * kMinute, "b").has_value());  // idle again at 13, dwell 2
  EXPECT_EQ(attract.scene_due(15 * kMinute, "b"), std::optional<std::string>("a"));
}

TEST(AttractScenes, TimeoutWakesTheLoopForTheNextTurn) {
  AttractMode attract(rotating({"a", "b"}, 0.0), 0);  // no drift: only the rotation wakes it
  EXPECT_EQ(attract.timeout_ms(0), 7 * 60 * 1000);
  EXPECT_EQ(attract.timeout_ms(7 * kMinute - 1), 1);
  attract.scene_due(7 * kMinute, "a");
  EXPECT_EQ(attract.timeout_ms(7 * kMinute), 2 * 60 * 1000);
}

TEST(AttractScenes, OffWithoutScenesOrIdleTimeAndNothingForOneShownScene) {
  AttractMode none(rotating({}), 0);
  EXPECT_FALSE(none.scene_due(60 * kMinute, "a").has_value());
  AttractSettings off = rotating({"a", "b"});
  off.idle_minutes = 0.0;
  AttractMode never(off, 0);
  EXPECT_FALSE(never.scene_due(60 * kMinute, "a").has_value());
  EXPECT_EQ(never.timeout_ms(0), -1);
  AttractMode single(rotating({"a"}), 0);
  EXPECT_FALSE(single.scene_due(60 * kMinute, "a").has_value());
}

TEST(AttractScenes, NewSettingsGiveTheShownSceneAWholeDwell) {
  AttractMode attract(rotating({"a", "b"}), 0);
  AttractSettings longer = rotating({"a", "b"});
  longer.dwell_minutes = 10.0;
  attract.set_settings(longer, 6 * kMinute);
  EXPECT_FALSE(attract.scene_due(16 * kMinute - 1, "a").has_value());
  EXPECT_EQ(attract.scene_due(16 * kMinute, "a"), std::optional<std::string>("b"));
}

}  // namespace
}  // namespace hatchlight::app
