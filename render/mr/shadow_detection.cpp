#include "mr/shadow_detection.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace hatchlight::mr {

namespace {

// Shadow and lit levels closer than this (8-bit luma) are not told apart.
constexpr float kMinContrastLevels = 8.0f;

// The shadow and lit levels vary over windows of ~100 px, so they are computed at
// 1/kLevelScale of the resolution (block means) and interpolated back: ~1/64 of the cost.
constexpr int kLevelScale = 8;

// Mean of `gray` over the pixels of `reference` (0/255) in a square window around every pixel
// of the small grid; `fallback` where the window holds no reference pixel. CV_32F, small size.
cv::Mat local_mean_small(const cv::Mat& gray, const cv::Mat& reference, cv::Size small,
                         int window_px, double fallback) {
  cv::Mat masked;
  cv::bitwise_and(gray, reference, masked);
  cv::Mat masked_small;
  cv::Mat weight_small;
  // Block means: masked = Σ gray·[ref] / 64, weight = 255 · Σ [ref] / 64 (CV_32F, exact).
  cv::Mat masked_f;
  cv::Mat reference_f;
  cv::resize(masked, masked_small, small, 0, 0, cv::INTER_AREA);
  cv::resize(reference, weight_small, small, 0, 0, cv::INTER_AREA);
  masked_small.convertTo(masked_f, CV_32F);
  weight_small.convertTo(reference_f, CV_32F);
  const int window_small = std::max(1, window_px / kLevelScale) | 1;
  cv::Mat sum;
  cv::Mat weight;
  cv::boxFilter(masked_f, sum, CV_32F, {window_small, window_small}, cv::Point(-1, -1), false,
                cv::BORDER_CONSTANT);
  cv::boxFilter(reference_f, weight, CV_32F, {window_small, window_small}, cv::Point(-1, -1), false,
                cv::BORDER_CONSTANT);
  cv::Mat mean(small, CV_32F, cv::Scalar(fallback));
  const float min_weight = 0.5f;  // of 255: half a reference pixel's share of a block
  cv::Mat ratio;
  cv::divide(sum * 255.0f, cv::max(weight, min_weight), ratio);
  ratio.copyTo(mean, weight > min_weight);
  return mean;
}

// Per pixel: the luma halfway between the local shadow and lit levels (CV_8UC1), and whether
// those levels differ enough to tell shadow from lit (0/255).
struct LocalLevels {
  cv::Mat midpoint;
  cv::Mat contrast;
};

LocalLevels local_levels(const cv::Mat& gray, const cv::Mat& shadow_reference,
                         const cv::Mat& lit_reference, int window_px) {
  const cv::Size small((gray.cols + kLevelScale - 1) / kLevelScale,
                       (gray.rows + kLevelScale - 1) / kLevelScale);
  const double shadow_level = cv::mean(gray, shadow_reference)[0];
  const double lit_level = cv::mean(gray, lit_reference)[0];
  const cv::Mat shadow = local_mean_small(gray, shadow_reference, small, window_px, shadow_level);
  const cv::Mat lit = local_mean_small(gray, lit_reference, small, window_px, lit_level);
  cv::Mat midpoint_small;
  cv::Mat((shadow + lit) * 0.5f).convertTo(midpoint_small, CV_8U);
  const cv::Mat contrast_small = (lit - shadow) > kMinContrastLevels;
  LocalLevels levels;
  cv::resize(midpoint_small, levels.midpoint, gray.size(), 0, 0, cv::INTER_LINEAR);
  cv::resize(contrast_small, levels.contrast, gray.size(), 0, 0, cv::INTER_NEAREST);
  return levels;
}

// Distance (px) of every pixel to the nearest pixel outside `mask` (0 outside it). Euclidean:
// a square (chessboard) band instead reaches too far along diagonals (mean BER 7.7 % instead
// of 6.6 % on the shared photos).
cv::Mat distance_inside(const cv::Mat& mask) {
  cv::Mat distance;
  cv::distanceTransform(mask, distance, cv::DIST_L2, cv::DIST_MASK_3, CV_32F);
  return distance;
}

}  // namespace

std::array<double, 3> shadow_scale(const cv::Mat& bgr, const cv::Mat& hard_mask,
                                   const cv::Mat& region) {
  std::array<double, 3> rho = {1.0, 1.0, 1.0};
  cv::Mat lit = hard_mask < 128;
  cv::Mat shadow = hard_mask >= 128;
  if (!region.empty()) {
    lit &= region;
    shadow &= region;
  }
  if (cv::countNonZero(shadow) == 0 || cv::countNonZero(lit) == 0) return rho;
  const cv::Scalar inside = cv::mean(bgr, shadow);
  const cv::Scalar outside = cv::mean(bgr, lit);
  for (int c = 0; c < 3; ++c) rho[c] = outside[c] > 0.0 ? inside[c] / outside[c] : 1.0;
  return rho;
}

cv::Mat soften_border(const cv::Mat& hard_mask, int border_px) {
  const cv::Mat shadow = hard_mask >= 128;
  if (border_px <= 0) return shadow.clone();
  // Coverage of a (2·border+1)² box: a linear ramp across a straight edge, 255 deep inside,
  // 0 far outside; then the quadratic ease (2t² up to the middle, 1 − 2(1−t)² after it).
  cv::Mat coverage;
  cv::blur(shadow, coverage, {2 * border_px + 1, 2 * border_px + 1}, cv::Point(-1, -1),
           cv::BORDER_REPLICATE);
  cv::Mat ease(1, 256, CV_8U);
  for (int i = 0; i < 256; ++i) {
    const double t = i / 255.0;
    const double eased = t < 0.5 ? 2.0 * t * t : 1.0 - 2.0 * (1.0 - t) * (1.0 - t);
    ease.at<std::uint8_t>(i) = static_cast<std::uint8_t>(std::lround(eased * 255.0));
  }
  cv::Mat soft;
  cv::LUT(coverage, ease, soft);
  return soft;
}

namespace {

// The grown real-shadow region (255/0) of one window of the photo that holds the whole estimate
// and its surroundings (see detect_shadow).
cv::Mat grow_shadow_region(const cv::Mat& bgr, const cv::Mat& estimate,
                           const DetectionParams& params) {
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  if (params.blur_sigma_px > 0.0)
    cv::GaussianBlur(gray, gray, cv::Size(0, 0), params.blur_sigma_px);

  // Where the estimate is sure (farther than the band from its border) and where it is not.
  const cv::Mat expected = estimate >= 128;
  const float band = static_cast<float>(params.band_px);
  const cv::Mat depth_in = distance_inside(expected);
  const cv::Mat depth_out = distance_inside(~expected);
  const cv::Mat sure_shadow = depth_in > band;
  const cv::Mat sure_lit = depth_out > band;
  const cv::Mat band_mask = ~sure_shadow & ~sure_lit;
  // The lit surroundings the shadow is compared with: a ring just beyond the band.
  const cv::Mat lit_ring = sure_lit & (depth_out <= 3.0f * band);

  // Shadow-like: darker than halfway between the local shadow and lit levels. Local (a window
  // a few bands wide) because a photo holds several surfaces of different albedo. Where the
  // shadow is not clearly darker than its surroundings the photo cannot correct the estimate
  // there, so the estimate stands.
  cv::Mat shadow_reference = sure_shadow;
  if (cv::countNonZero(shadow_reference) == 0) shadow_reference = expected;  // a thin estimate
  cv::Mat lit_reference = lit_ring;
  if (cv::countNonZero(lit_reference) == 0) lit_reference = ~expected;
  const LocalLevels levels =
      local_levels(gray, shadow_reference, lit_reference, 8 * params.band_px + 1);
  const cv::Mat& contrast = levels.contrast;
  const cv::Mat dark = (gray < levels.midpoint) & contrast;

  // Edges only where the border may be; they stop the growth. One pixel wide: thickened
  // (3×3) they cut thin shadows full of texture edges into pieces the growth never reaches
  // (mean BER 10.1 % instead of 7.6 % on the shared photos).
  cv::Mat barrier;
  cv::Canny(gray, barrier, params.canny_low, params.canny_high);
  barrier &= band_mask;

  // Grow from the sure interior (and, for an estimate too thin to have one, its dark part)
  // through dark band pixels, not across edges.
  const cv::Mat seeds = sure_shadow | (shadow_reference & dark);
  const cv::Mat allowed = seeds | (band_mask & dark & ~barrier);
  cv::Mat labels;
  const int count = cv::connectedComponents(allowed, labels, 8, CV_32S);
  std::vector<std::uint8_t> seeded(static_cast<std::size_t>(count), 0);
  for (int y = 0; y < labels.rows; ++y) {
    const int* label = labels.ptr<int>(y);
    const std::uint8_t* seed = seeds.ptr<std::uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x) {
      if (seed[x]) seeded[static_cast<std::size_t>(label[x])] = 1;
    }
  }
  cv::Mat region = cv::Mat::zeros(bgr.size(), CV_8UC1);
  for (int y = 0; y < labels.rows; ++y) {
    const int* label = labels.ptr<int>(y);
    std::uint8_t* out = region.ptr<std::uint8_t>(y);
    for (int x = 0; x < labels.cols; ++x)
      out[x] = label[x] > 0 && seeded[static_cast<std::size_t>(label[x])] ? 255 : 0;
  }
  // The barrier pixels themselves: shadow where dark and next to the grown region.
  cv::Mat grown;
  cv::dilate(region, grown, cv::Mat());
  region |= grown & barrier & dark;
  region |= sure_shadow | (band_mask & ~contrast & expected);
  // Small holes (texture, a highlight) inside the shadow.
  cv::morphologyEx(region, region, cv::MORPH_CLOSE,
                   cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));

  return region;
}

// `box` grown by `margin_px` on every side, within `size`.
cv::Rect expanded(cv::Rect box, int margin_px, cv::Size size) {
  box.x -= margin_px;
  box.y -= margin_px;
  box.width += 2 * margin_px;
  box.height += 2 * margin_px;
  return box & cv::Rect(cv::Point(0, 0), size);
}

}  // namespace

ShadowDetection detect_shadow(const cv::Mat& bgr, const cv::Mat& estimate,
                              const DetectionParams& params) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("image must be 8-bit BGR");
  if (estimate.type() != CV_8UC1)
    throw std::invalid_argument("estimate must be an 8-bit single-channel mask");
  if (estimate.size() != bgr.size()) {
    throw std::invalid_argument("estimate is " + std::to_string(estimate.cols) + "x" +
                                std::to_string(estimate.rows) + ", image " +
                                std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
  }
  ShadowDetection result;
  result.hard_mask = cv::Mat::zeros(bgr.size(), CV_8UC1);
  const cv::Mat expected = estimate >= 128;
  if (cv::countNonZero(expected) == 0) {
    result.mask = result.hard_mask.clone();
    result.lit_px = static_cast<std::int64_t>(bgr.total());
    return result;
  }
  // Only the estimate's neighbourhood can change: the band, the lit ring (3 bands) and the
  // local-level window around them (4 bands more). Working in that window instead of the
  // whole frame makes the cost follow the shadows' size, not the camera's.
  const cv::Rect window = expanded(cv::boundingRect(expected), 7 * params.band_px + 1, bgr.size());
  grow_shadow_region(bgr(window), estimate(window), params).copyTo(result.hard_mask(window));
  result.shadow_px = cv::countNonZero(result.hard_mask);
  result.lit_px = static_cast<std::int64_t>(result.hard_mask.total()) - result.shadow_px;
  result.mask = cv::Mat::zeros(bgr.size(), CV_8UC1);
  if (result.shadow_px > 0) {
    const cv::Rect border =
        expanded(cv::boundingRect(result.hard_mask), params.soft_border_px + 2, bgr.size());
    soften_border(result.hard_mask(border), params.soft_border_px).copyTo(result.mask(border));
  }
  result.rho_bgr = shadow_scale(bgr, result.hard_mask);
  return result;
}

}  // namespace hatchlight::mr
