#include "camera/flashlight_tracker.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace hatchlight::camera {

FlashlightTracker::FlashlightTracker(TrackerConfig config) : config_(config) {}

std::optional<PixelPoint> FlashlightTracker::detect(const cv::Mat& bgr, int& area_px) {
  area_px = 0;
  cv::cvtColor(bgr, luma_, cv::COLOR_BGR2GRAY);
  if (config_.blur_sigma_px > 0.0) {
    cv::GaussianBlur(luma_, blurred_, cv::Size(0, 0), config_.blur_sigma_px);
  } else {
    luma_.copyTo(blurred_);
  }
  double brightest = 0.0;
  cv::minMaxLoc(blurred_, nullptr, &brightest);
  const double level =
      std::max<double>(config_.absolute_threshold, config_.relative_threshold * brightest);
  // Pixels strictly above `level` are candidates; a frame whose brightest pixel is the level
  // itself (flat, all saturated) has none.
  cv::threshold(blurred_, mask_, level, 255, cv::THRESH_BINARY);
  const int count = cv::connectedComponentsWithStats(mask_, labels_, stats_, centroids_, 8, CV_32S);

  // The blob with the most light above the level among those the area gate lets through.
  int best = 0;
  double best_mass = 0.0;
  double best_x = 0.0;
  double best_y = 0.0;
  for (int label = 1; label < count; ++label) {
    const int area = stats_.at<int>(label, cv::CC_STAT_AREA);
    if (area < config_.min_area_px || area > config_.max_area_px) continue;
    const cv::Rect box(
        stats_.at<int>(label, cv::CC_STAT_LEFT), stats_.at<int>(label, cv::CC_STAT_TOP),
        stats_.at<int>(label, cv::CC_STAT_WIDTH), stats_.at<int>(label, cv::CC_STAT_HEIGHT));
    double mass = 0.0;
    double sum_x = 0.0;
    double sum_y = 0.0;
    for (int y = box.y; y < box.y + box.height; ++y) {
      const int* label_row = labels_.ptr<int>(y);
      const std::uint8_t* luma_row = blurred_.ptr<std::uint8_t>(y);
      for (int x = box.x; x < box.x + box.width; ++x) {
        if (label_row[x] != label) continue;
        const double weight = luma_row[x] - level;
        mass += weight;
        sum_x += weight * x;
        sum_y += weight * y;
      }
    }
    if (mass > best_mass) {
      best = label;
      best_mass = mass;
      // +0.5: pixel (x, y) covers [x, x+1) × [y, y+1); its centre is the sample position.
      best_x = sum_x / mass + 0.5;
      best_y = sum_y / mass + 0.5;
    }
  }
  if (best == 0) return std::nullopt;
  area_px = stats_.at<int>(best, cv::CC_STAT_AREA);
  return PixelPoint{best_x, best_y};
}

TrackerUpdate FlashlightTracker::process(const cv::Mat& bgr, std::int64_t t_ns) {
  TrackerUpdate update;
  update.raw = detect(bgr, update.raw_area_px);
  const bool was_on = on_;
  if (update.raw) {
    update.detection = TrackerUpdate::Detection::Found;
    ++hits_;
    misses_ = 0;
    if (!on_ && hits_ >= config_.frames_to_switch_on) on_ = true;
  } else {
    ++misses_;
    hits_ = 0;
    if (on_ && misses_ >= config_.frames_to_switch_off) on_ = false;
  }

  if (update.raw) {
    if (!smoothed_ || !was_on) {
      smoothed_ = update.raw;  // (re)acquired: start from where it is, not where it was
    } else {
      const double dt_ms = static_cast<double>(t_ns - last_t_ns_) / 1e6;
      const double tau_ms = config_.smoothing_time_constant_ms;
      const double keep = tau_ms > 0.0 && dt_ms > 0.0 ? std::exp(-dt_ms / tau_ms) : 0.0;
      smoothed_->x_px = keep * smoothed_->x_px + (1.0 - keep) * update.raw->x_px;
      smoothed_->y_px = keep * smoothed_->y_px + (1.0 - keep) * update.raw->y_px;
    }
    last_t_ns_ = t_ns;
  }
  if (!on_ && !update.raw) smoothed_.reset();
  update.on = on_;
  update.switched = on_ != was_on;
  if (on_) update.smoothed = smoothed_;
  return update;
}

}  // namespace hatchlight::camera
