#pragma once
// A generated camera view with known ground truth, for tests and for running the daemon with
// no camera: a flashlight (a bright disc with a saturated core and a soft rim) moving on an
// ellipse, on a noisy background, with the distractors a real room has: its specular
// reflection in a glass case (small, mirrored), a fixed ceiling lamp (bright, but dimmer than
// a flashlight aimed at the lens), a blown-out window (saturated, large), and now and then an
// exposure burst (the whole frame saturated), a dropped frame (empty) and the flashlight
// switched off for a while. Deterministic: frame i is the same picture on every run.
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "camera/camera_geometry.h"

namespace hatchlight::camera {

struct SyntheticSceneConfig {
  int width_px = 640;
  int height_px = 480;
  double frames_per_s = 30.0;
  double orbit_period_s = 6.0;  // one turn of the flashlight's ellipse
  double flashlight_radius_px = 14.0;
  bool distractors = true;  // reflection, lamp, window
  // Every Nth frame (0: never), counted from frame 1: empty, or fully saturated for 2 frames.
  int dropout_every_frames = 47;
  int burst_every_frames = 71;
  // The flashlight is off for `off_for_s` at the end of every `off_every_s` (0: always on).
  double off_every_s = 5.0;
  double off_for_s = 0.8;
  std::uint64_t noise_seed = 7;
  double noise_sigma = 4.0;  // 8-bit levels
};

struct SyntheticTruth {
  bool flashlight_on = false;
  PixelPoint flashlight = {};  // centre, when on
  bool dropped = false;        // the frame is empty
  bool burst = false;          // the frame is saturated everywhere
};

struct SyntheticFrame {
  cv::Mat bgr;
  SyntheticTruth truth;
};

class SyntheticScene {
 public:
  explicit SyntheticScene(SyntheticSceneConfig config);
  SyntheticFrame render(std::int64_t frame_index) const;
  const SyntheticSceneConfig& config() const { return config_; }

 private:
  SyntheticSceneConfig config_;
  static constexpr int kNoisePatterns = 5;
  cv::Mat background_;               // gradient, lamp and window: everything that does not move
  std::vector<cv::Mat> noise_up_;    // per pattern: noise > 0, as 8-bit
  std::vector<cv::Mat> noise_down_;  // per pattern: -noise where noise < 0
};

}  // namespace hatchlight::camera
