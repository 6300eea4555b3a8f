#pragma once
// Finds a visitor's flashlight in camera frames. Per frame: luma, Gaussian blur (sensor noise
// and single hot pixels), threshold at the higher of an absolute level and a fraction of the
// frame's brightest pixel (a lamp or a lit wall stays below a flashlight pointed at the lens),
// connected components gated by area (a specular glint is too small, a blown-out window or an
// exposure burst too large), the brightest surviving blob's intensity-weighted centroid. Over
// frames: exponential smoothing of the centroid by a time constant (frame rate independent)
// and on/off hysteresis, so one missed or spurious frame neither drops nor moves the light.
// Pure: frames in, plain values out.
#include <cstdint>
#include <optional>

#include <opencv2/core.hpp>

#include "camera/camera_geometry.h"

namespace hatchlight::camera {

struct TrackerConfig {
  double blur_sigma_px = 1.5;
  int absolute_threshold = 200;      // 8-bit luma after blur
  double relative_threshold = 0.85;  // of the frame's brightest blurred luma
  int min_area_px = 30;              // blobs outside [min, max] are not a flashlight
  int max_area_px = 5000;
  double smoothing_time_constant_ms = 30.0;  // 0: no smoothing
  int frames_to_switch_on = 2;               // consecutive detections before the light follows
  int frames_to_switch_off = 5;  // consecutive misses before the flashlight counts as off
};

// What one frame showed.
struct TrackerUpdate {
  enum class Detection {
    Found,   // a blob passed every gate
    Missed,  // no blob did (flashlight off, hidden, or only distractors)
  };
  Detection detection = Detection::Missed;
  std::optional<PixelPoint> raw = {};  // this frame's centroid, when found
  int raw_area_px = 0;
  bool on = false;  // after hysteresis
  // While on: the smoothed centroid (held through misses shorter than the off hysteresis).
  std::optional<PixelPoint> smoothed = {};
  bool switched = false;  // `on` changed with this frame
};

class FlashlightTracker {
 public:
  explicit FlashlightTracker(TrackerConfig config);

  // `bgr` must be a valid CV_8UC3 frame (see frame_problem); `t_ns` increases.
  TrackerUpdate process(const cv::Mat& bgr, std::int64_t t_ns);
  bool on() const { return on_; }
  const TrackerConfig& config() const { return config_; }

 private:
  std::optional<PixelPoint> detect(const cv::Mat& bgr, int& area_px);

  TrackerConfig config_;
  // Scratch images reused frame to frame (no allocation once sizes settle).
  cv::Mat luma_;
  cv::Mat blurred_;
  cv::Mat mask_;
  cv::Mat labels_;
  cv::Mat stats_;
  cv::Mat centroids_;

  bool on_ = false;
  int hits_ = 0;    // consecutive detections
  int misses_ = 0;  // consecutive misses
  std::optional<PixelPoint> smoothed_;
  std::int64_t last_t_ns_ = 0;
};

}  // namespace hatchlight::camera
