#include "mr/shadow_detection.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace hatchlight::mr {

namespace {

// Shadow and lit levels closer than this (8-bit luma) are not told apart.
constexpr float kMinContrastLevels = 8.0f;

// Distance (px) of every pixel to the nearest pixel outside `mask` (0 outside it).
cv::Mat distance_inside(const cv::Mat& mask) {
  cv::Mat distance;
  cv::distanceTransform(mask, distance, cv::DIST_L2, cv::DIST_MASK_3, CV_32F);
  return distance;
}

// Mean of `values` over `weights` (0/1) in a square window around every pixel; `fallback`
// where the window holds no weight.
cv::Mat local_mean(const cv::Mat& values, const cv::Mat& weights, int window_px, double fallback) {
  cv::Mat sum;
  cv::Mat count;
  const cv::Size window(window_px, window_px);
  cv::boxFilter(values.mul(weights), sum, CV_32F, window, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
  cv::boxFilter(weights, count, CV_32F, window, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
  cv::Mat mean(values.size(), CV_32F, cv::Scalar(fallback));
  cv::Mat has = count > 0.5f;
  cv::Mat ratio;
  cv::divide(sum, cv::max(count, 1.0f), ratio);
  ratio.copyTo(mean, has);
  return mean;
}

}  // namespace

std::array<double, 3> shadow_scale(const cv::Mat& bgr, const cv::Mat& hard_mask) {
  std::array<double, 3> rho = {1.0, 1.0, 1.0};
  const cv::Mat lit = hard_mask < 128;
  const cv::Mat shadow = hard_mask >= 128;
  if (cv::countNonZero(shadow) == 0 || cv::countNonZero(lit) == 0) return rho;
  const cv::Scalar inside = cv::mean(bgr, shadow);
  const cv::Scalar outside = cv::mean(bgr, lit);
  for (int c = 0; c < 3; ++c) rho[c] = outside[c] > 0.0 ? inside[c] / outside[c] : 1.0;
  return rho;
}

cv::Mat soften_border(const cv::Mat& hard_mask, int border_px) {
  const cv::Mat shadow = hard_mask >= 128;
  if (border_px <= 0) return shadow.clone();
  const cv::Mat inside = distance_inside(shadow);
  const cv::Mat outside = distance_inside(~shadow);
  cv::Mat soft(hard_mask.size(), CV_8UC1);
  const float width = static_cast<float>(border_px);
  for (int y = 0; y < soft.rows; ++y) {
    const float* in = inside.ptr<float>(y);
    const float* out = outside.ptr<float>(y);
    std::uint8_t* row = soft.ptr<std::uint8_t>(y);
    for (int x = 0; x < soft.cols; ++x) {
      // Signed distance to the edge, pixel centres: +0.5 just inside, −0.5 just outside.
      const float signed_px = in[x] > 0.0f ? in[x] - 0.5f : -(out[x] - 0.5f);
      const float t = std::clamp((signed_px + width) / (2.0f * width), 0.0f, 1.0f);
      const float eased = t < 0.5f ? 2.0f * t * t : 1.0f - 2.0f * (1.0f - t) * (1.0f - t);
      row[x] = static_cast<std::uint8_t>(eased * 255.0f + 0.5f);
    }
  }
  return soft;
}

ShadowDetection detect_shadow(const cv::Mat& bgr, const cv::Mat& estimate, const DetectionParams& params) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw std::invalid_argument("image must be 8-bit BGR");
  if (estimate.type() != CV_8UC1) throw std::invalid_argument("estimate must be an 8-bit single-channel mask");
  if (estimate.size() != bgr.size()) {
    throw std::invalid_argument("estimate is " + std::to_string(estimate.cols) + "x" + std::to_string(estimate.rows) +
                                ", image " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows));
  }
  const float band = static_cast<float>(params.band_px);
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  if (params.blur_sigma_px > 0.0) cv::GaussianBlur(gray, gray, cv::Size(0, 0), params.blur_sigma_px);

  // Where the estimate is sure (farther than the band from its border) and where it is not.
  const cv::Mat expected = estimate >= 128;
  const cv::Mat depth_in = distance_inside(expected);
  const cv::Mat depth_out = distance_inside(~expected);
  const cv::Mat sure_shadow = depth_in > band;
  const cv::Mat sure_lit = depth_out > band;
  const cv::Mat band_mask = ~sure_shadow & ~sure_lit;
  // The lit surroundings the shadow is compared with: a ring just beyond the band.
  const cv::Mat lit_ring = sure_lit & (depth_out <= 3.0f * band);

  ShadowDetection result;
  if (cv::countNonZero(expected) == 0) {
    result.hard_mask = cv::Mat::zeros(bgr.size(), CV_8UC1);
    result.mask = result.hard_mask.clone();
    result.lit_px = static_cast<std::int64_t>(bgr.total());
    return result;
  }

  // Shadow-like: darker than halfway between the local shadow and lit levels. Local (a window
  // a few bands wide) because a photo holds several surfaces of different albedo.
  cv::Mat luma;
  gray.convertTo(luma, CV_32F);
  cv::Mat shadow_reference = sure_shadow;
  if (cv::countNonZero(shadow_reference) == 0) shadow_reference = expected;  // a thin estimate
  cv::Mat lit_reference = lit_ring;
  if (cv::countNonZero(lit_reference) == 0) lit_reference = ~expected;
  cv::Mat shadow_weight;
  cv::Mat lit_weight;
  shadow_reference.convertTo(shadow_weight, CV_32F, 1.0 / 255.0);
  lit_reference.convertTo(lit_weight, CV_32F, 1.0 / 255.0);
  const double shadow_level = cv::mean(luma, shadow_reference)[0];
  const double lit_level = cv::mean(luma, lit_reference)[0];
  const int window = 8 * params.band_px + 1;
  const cv::Mat local_shadow = local_mean(luma, shadow_weight, window, shadow_level);
  const cv::Mat local_lit = local_mean(luma, lit_weight, window, lit_level);
  // Where the shadow is not clearly darker than its surroundings the photo cannot correct the
  // estimate there, so the estimate stands.
  const cv::Mat contrast = (local_lit - local_shadow) > kMinContrastLevels;
  const cv::Mat dark = (luma < 0.5f * (local_shadow + local_lit)) & contrast;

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
    for (int x = 0; x < labels.cols; ++x) out[x] = label[x] > 0 && seeded[static_cast<std::size_t>(label[x])] ? 255 : 0;
  }
  // The barrier pixels themselves: shadow where dark and next to the grown region.
  cv::Mat grown;
  cv::dilate(region, grown, cv::Mat());
  region |= grown & barrier & dark;
  region |= sure_shadow | (band_mask & ~contrast & expected);
  // Small holes (texture, a highlight) inside the shadow.
  cv::morphologyEx(region, region, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {5, 5}));

  result.hard_mask = region;
  result.shadow_px = cv::countNonZero(region);
  result.lit_px = static_cast<std::int64_t>(region.total()) - result.shadow_px;
  result.mask = soften_border(region, params.soft_border_px);
  result.rho_bgr = shadow_scale(bgr, region);
  return result;
}

}  // namespace hatchlight::mr
