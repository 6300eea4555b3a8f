#include "camera/synthetic_scene.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace hatchlight::camera {

namespace {

// A disc of `peak` out to `core` of the radius, falling linearly to nothing at the radius
// (max-blended, so it never darkens what is under it).
void draw_glow(cv::Mat& bgr, PixelPoint centre, double radius_px, double core_fraction,
               double peak) {
  const int x0 = std::max(0, static_cast<int>(std::floor(centre.x_px - radius_px)));
  const int x1 = std::min(bgr.cols - 1, static_cast<int>(std::ceil(centre.x_px + radius_px)));
  const int y0 = std::max(0, static_cast<int>(std::floor(centre.y_px - radius_px)));
  const int y1 = std::min(bgr.rows - 1, static_cast<int>(std::ceil(centre.y_px + radius_px)));
  for (int y = y0; y <= y1; ++y) {
    cv::Vec3b* row = bgr.ptr<cv::Vec3b>(y);
    for (int x = x0; x <= x1; ++x) {
      const double r = std::hypot(x + 0.5 - centre.x_px, y + 0.5 - centre.y_px) / radius_px;
      if (r >= 1.0) continue;
      const double fall = r <= core_fraction ? 1.0 : (1.0 - r) / (1.0 - core_fraction);
      const auto level = static_cast<std::uint8_t>(std::clamp(peak * fall, 0.0, 255.0));
      for (int c = 0; c < 3; ++c) row[x][c] = std::max(row[x][c], level);
    }
  }
}

}  // namespace

SyntheticScene::SyntheticScene(SyntheticSceneConfig config) : config_(config) {
  background_.create(config_.height_px, config_.width_px, CV_8UC3);
  for (int y = 0; y < config_.height_px; ++y) {
    cv::Vec3b* row = background_.ptr<cv::Vec3b>(y);
    for (int x = 0; x < config_.width_px; ++x) {
      // A dim room, a little warmer on the left.
      const double t = static_cast<double>(x) / config_.width_px;
      row[x] =
          cv::Vec3b(static_cast<std::uint8_t>(50 + 30 * t), static_cast<std::uint8_t>(60 + 20 * t),
                    static_cast<std::uint8_t>(80 - 10 * t));
    }
  }
  if (config_.noise_sigma > 0.0) {
    // Sensor noise: a few fixed patterns cycled by frame index (generating Gaussian noise for
    // every frame costs more than everything else the scene does), each split into what it
    // adds and what it takes away so it applies with saturating 8-bit arithmetic.
    cv::RNG rng(config_.noise_seed);
    for (int i = 0; i < kNoisePatterns; ++i) {
      cv::Mat noise(background_.size(), CV_16SC3);
      rng.fill(noise, cv::RNG::NORMAL, 0.0, config_.noise_sigma);
      cv::Mat up;
      cv::Mat down;
      cv::max(noise, 0, up);
      cv::max(-noise, 0, down);
      up.convertTo(noise_up_.emplace_back(), CV_8UC3);
      down.convertTo(noise_down_.emplace_back(), CV_8UC3);
    }
  }
  if (!config_.distractors) return;
  const double w = config_.width_px;
  const double h = config_.height_px;
  // Ceiling lamp: bright, soft, fixed; dimmer than a flashlight aimed at the lens.
  draw_glow(background_, {0.12 * w, 0.14 * h}, 0.035 * w, 0.3, 185.0);
  // Window: large and blown out.
  cv::rectangle(background_, cv::Point(static_cast<int>(0.72 * w), static_cast<int>(0.03 * h)),
                cv::Point(static_cast<int>(0.92 * w), static_cast<int>(0.22 * h)),
                cv::Scalar(250, 252, 252), cv::FILLED);
}

SyntheticFrame SyntheticScene::render(std::int64_t frame_index) const {
  SyntheticFrame frame;
  const std::int64_t n = frame_index + 1;
  if (config_.dropout_every_frames > 0 && n % config_.dropout_every_frames == 0) {
    frame.truth.dropped = true;
    return frame;
  }
  const double t_s = static_cast<double>(frame_index) / config_.frames_per_s;
  const double w = config_.width_px;
  const double h = config_.height_px;
  const double phase = 2.0 * std::numbers::pi * t_s / config_.orbit_period_s;
  // The ellipse keeps clear of the lamp and window so a distractor is never *on* the light.
  frame.truth.flashlight = {0.5 * w + 0.27 * w * std::cos(phase),
                            0.6 * h + 0.22 * h * std::sin(phase)};
  frame.truth.flashlight_on =
      config_.off_every_s <= 0.0 ||
      std::fmod(t_s, config_.off_every_s) < config_.off_every_s - config_.off_for_s;

  const bool burst =
      config_.burst_every_frames > 0 &&
      (n % config_.burst_every_frames == 0 || (n - 1) % config_.burst_every_frames == 0) && n > 1;
  if (burst) {
    frame.truth.burst = true;
    frame.bgr = cv::Mat(config_.height_px, config_.width_px, CV_8UC3, cv::Scalar(255, 255, 255));
    return frame;
  }
  frame.bgr = background_.clone();
  if (frame.truth.flashlight_on) {
    draw_glow(frame.bgr, frame.truth.flashlight, config_.flashlight_radius_px, 0.55, 255.0);
    if (config_.distractors) {
      // Its reflection in the glass case: a small glint mirrored across the image centre.
      draw_glow(frame.bgr, {w - frame.truth.flashlight.x_px, h - 0.6 * frame.truth.flashlight.y_px},
                0.22 * config_.flashlight_radius_px, 0.5, 255.0);
    }
  }
  if (!noise_up_.empty()) {
    const std::size_t pattern = static_cast<std::size_t>(frame_index) % noise_up_.size();
    cv::add(frame.bgr, noise_up_[pattern], frame.bgr);  // saturating
    cv::subtract(frame.bgr, noise_down_[pattern], frame.bgr);
  }
  return frame;
}

}  // namespace hatchlight::camera
