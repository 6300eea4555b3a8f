// The tracker on generated sequences with known ground truth: distractors (reflection, lamp,
// blown-out window), exposure bursts, dropped frames and the flashlight switched off. The
// angular error between the tracked and true light direction is printed and bounded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "camera/camera_geometry.h"
#include "camera/flashlight_tracker.h"
#include "camera/frame_check.h"
#include "camera/synthetic_scene.h"

namespace hatchlight::camera {
namespace {

constexpr double kFramesPerS = 30.0;
constexpr std::int64_t kFrameNs = static_cast<std::int64_t>(1e9 / kFramesPerS);

struct RunStats {
  std::vector<double> raw_error_deg;       // per frame with a raw detection while truly on
  std::vector<double> smoothed_error_deg;  // per frame the tracker is on while truly on
  int false_on_frames =
      0;  // tracker on although the flashlight was off for longer than the off hysteresis
  int missed_on_frames = 0;  // tracker off although on for longer than the on hysteresis
  int dropped = 0;
  int bursts = 0;
  int frames = 0;
};

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

RunStats run(const SyntheticSceneConfig& scene_config, const TrackerConfig& tracker_config,
             const CameraGeometry& geometry, int frames) {
  const SyntheticScene scene(scene_config);
  FlashlightTracker tracker(tracker_config);
  RunStats stats;
  // Frames since the truth last switched, to forgive the hysteresis its designed lag.
  int same_truth_for = 0;
  bool last_truth = false;
  for (int i = 0; i < frames; ++i) {
    const SyntheticFrame frame = scene.render(i);
    ++stats.frames;
    if (frame_problem(frame.bgr)) {
      ++stats.dropped;
      continue;  // what the daemon does: a bad frame is neither a hit nor a miss
    }
    stats.bursts += frame.truth.burst ? 1 : 0;
    const TrackerUpdate update = tracker.process(frame.bgr, i * kFrameNs);
    const bool truth = frame.truth.flashlight_on;
    same_truth_for = truth == last_truth ? same_truth_for + 1 : 0;
    last_truth = truth;
    const LightDirection true_direction = geometry.direction_of(frame.truth.flashlight);
    if (truth && update.raw)
      stats.raw_error_deg.push_back(
          angle_between_deg(geometry.direction_of(*update.raw), true_direction));
    if (truth && update.on && update.smoothed) {
      stats.smoothed_error_deg.push_back(
          angle_between_deg(geometry.direction_of(*update.smoothed), true_direction));
    }
    // Bursts and drops delay the hysteresis by a few frames: allow them.
    const int slack =
        std::max(tracker_config.frames_to_switch_on, tracker_config.frames_to_switch_off) + 3;
    if (same_truth_for > slack) {
      if (update.on && !truth) ++stats.false_on_frames;
      if (!update.on && truth) ++stats.missed_on_frames;
    }
  }
  return stats;
}

void report(const char* name, const RunStats& stats) {
  std::printf(
      "[%s] %d frames (%d dropped, %d burst): raw error mean %.3f° p95 %.3f° max %.3f°; "
      "smoothed error mean %.3f° p95 %.3f° max %.3f°; false on %d, missed on %d frames\n",
      name, stats.frames, stats.dropped, stats.bursts, mean(stats.raw_error_deg),
      percentile(stats.raw_error_deg, 0.95), percentile(stats.raw_error_deg, 1.0),
      mean(stats.smoothed_error_deg), percentile(stats.smoothed_error_deg, 0.95),
      percentile(stats.smoothed_error_deg, 1.0), stats.false_on_frames, stats.missed_on_frames);
}

const CameraGeometry kGeometry({500.0, 500.0, 320.0, 240.0},
                               {.yaw_deg = 180.0, .pitch_deg = 35.0, .roll_deg = 0.0});

TEST(FlashlightTracker, CleanSequenceIsTrackedToASmallFractionOfADegree) {
  SyntheticSceneConfig scene;
  scene.distractors = false;
  scene.dropout_every_frames = 0;
  scene.burst_every_frames = 0;
  scene.off_every_s = 0.0;
  TrackerConfig tracker;
  tracker.smoothing_time_constant_ms = 0.0;  // raw positions: the detector's own error
  const RunStats stats = run(scene, tracker, kGeometry, 300);
  report("clean", stats);
  ASSERT_GT(stats.raw_error_deg.size(), 290u);
  // 0.1° is 0.9 px at fx = 500: the disc's centroid under noise is far better than that.
  EXPECT_LT(mean(stats.raw_error_deg), 0.1);
  EXPECT_LT(percentile(stats.raw_error_deg, 1.0), 0.3);
  EXPECT_EQ(stats.missed_on_frames, 0);
}

TEST(FlashlightTracker, DistractorsDropoutsAndBurstsDoNotMoveTheLight) {
  SyntheticSceneConfig scene;  // everything on
  const TrackerConfig tracker;
  const RunStats stats = run(scene, tracker, kGeometry, 900);  // 30 s
  report("distractors", stats);
  ASSERT_GT(stats.dropped, 10);
  ASSERT_GT(stats.bursts, 10);
  // A distractor taken for the flashlight would be tens of degrees off.
  EXPECT_LT(percentile(stats.raw_error_deg, 1.0), 0.5);
  EXPECT_LT(mean(stats.raw_error_deg), 0.15);
  // Smoothing lags a moving light by about speed × time constant: the orbit moves ≈ 150 px/s
  // (≈ 17°/s at fx = 500), so τ = 30 ms lags ≈ 0.5°.
  EXPECT_LT(mean(stats.smoothed_error_deg), 1.0);
  EXPECT_LT(percentile(stats.smoothed_error_deg, 0.95), 1.5);
  // Off periods are seen as off, and the light is never dropped while the flashlight is on.
  EXPECT_EQ(stats.false_on_frames, 0);
  EXPECT_EQ(stats.missed_on_frames, 0);
}

TEST(FlashlightTracker, WithoutTheAreaGateTheWindowWins) {
  // The test above passes because of the gate, not by luck: open it and the blown-out
  // window (larger, brighter in total) is taken for the flashlight.
  SyntheticSceneConfig scene;
  scene.dropout_every_frames = 0;
  scene.burst_every_frames = 0;
  scene.off_every_s = 0.0;
  TrackerConfig tracker;
  tracker.max_area_px = 1'000'000;
  const RunStats stats = run(scene, tracker, kGeometry, 60);
  report("no area gate", stats);
  EXPECT_GT(mean(stats.raw_error_deg), 10.0);
}

TEST(FlashlightTracker, HysteresisIgnoresOneMissedFrameAndSwitchesOffAfterEnough) {
  TrackerConfig config;
  config.frames_to_switch_on = 2;
  config.frames_to_switch_off = 3;
  FlashlightTracker tracker(config);
  cv::Mat dark(120, 160, CV_8UC3, cv::Scalar(40, 40, 40));
  cv::Mat lit = dark.clone();
  cv::circle(lit, {80, 60}, 8, cv::Scalar(255, 255, 255), cv::FILLED);
  std::int64_t t = 0;
  auto step = [&](const cv::Mat& frame) { return tracker.process(frame, t += kFrameNs); };
  EXPECT_FALSE(step(lit).on);  // one detection is not yet "on"
  const TrackerUpdate second = step(lit);
  EXPECT_TRUE(second.on);
  EXPECT_TRUE(second.switched);
  ASSERT_TRUE(second.smoothed);
  EXPECT_NEAR(second.smoothed->x_px, 80.5, 0.2);
  EXPECT_NEAR(second.smoothed->y_px, 60.5, 0.2);
  EXPECT_TRUE(step(dark).on);  // one miss holds the light where it was
  EXPECT_TRUE(step(dark).on);
  EXPECT_TRUE(step(lit).on);  // back before the off hysteresis ran out
  step(dark);
  step(dark);
  const TrackerUpdate off = step(dark);
  EXPECT_FALSE(off.on);
  EXPECT_TRUE(off.switched);
  EXPECT_FALSE(off.smoothed);
}

TEST(FlashlightTracker, FlatOrSaturatedFramesFindNothing) {
  // 640×480: a saturated frame is far larger than the area gate.
  FlashlightTracker tracker({});
  for (int level : {0, 128, 255}) {
    const TrackerUpdate update =
        tracker.process(cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(level)), 0);
    EXPECT_EQ(update.detection, TrackerUpdate::Detection::Missed) << "level " << level;
  }
}

TEST(FrameCheck, RejectsEmptyWrongTypeAndOversizedFrames) {
  EXPECT_TRUE(frame_problem(cv::Mat()));
  EXPECT_TRUE(frame_problem(cv::Mat(10, 10, CV_8UC1)));
  EXPECT_TRUE(frame_problem(cv::Mat(10, 10, CV_32FC3)));
  EXPECT_TRUE(frame_problem(cv::Mat(1, kMaxFrameSidePx + 1, CV_8UC3)));
  EXPECT_FALSE(frame_problem(cv::Mat(10, 10, CV_8UC3)));
  EXPECT_NE(frame_problem(cv::Mat())->find("empty"), std::string::npos);
}

}  // namespace
}  // namespace hatchlight::camera
