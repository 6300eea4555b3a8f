#pragma once
// Real-shadow detection for mixed reality (after Jacobs et al.): a geometric estimate of where
// real shadows fall (approximate real geometry and light) is refined against the photo.
// Canny edges are searched only in a band around the estimate's border; region growing from
// the estimate's sure interior fills the shadow up to those edges through pixels that look like
// shadow (darker than the lit surroundings, as dark as the sure interior); the result gets a
// soft quadratic border (grey) so a virtual shadow blended against it shows no seam; and the
// per-channel scale ρ_c = mean(C_c in shadow) / mean(C_c outside) says how much a shadow darkens
// each channel of this surface. Pure: images in, images and numbers out.
#include <array>
#include <cstdint>

#include <opencv2/core.hpp>

namespace hatchlight::mr {

struct DetectionParams {
  // Half-width of the search band around the estimate's border. 12 px was best of 12, 16, 20
  // and 24 on the shared photos' evaluation (which is therefore not a held-out measure).
  int band_px = 12;
  double canny_low = 30.0;  // Canny hysteresis thresholds on 8-bit luma
  double canny_high = 90.0;
  double blur_sigma_px = 1.2;  // before Canny: texture and JPEG noise
  int soft_border_px = 3;      // half-width of the grey border across the edge
};

struct ShadowDetection {
  cv::Mat mask;       // CV_8UC1, 255 shadow, 0 lit, grey on the soft border
  cv::Mat hard_mask;  // CV_8UC1, 255/0 before softening
  std::array<double, 3> rho_bgr = {1.0, 1.0, 1.0};  // shadow / lit, per channel (B, G, R)
  std::int64_t shadow_px = 0;                       // pixels of hard_mask that are shadow
  std::int64_t lit_px = 0;
};

// `bgr`: CV_8UC3 photo; `estimate`: CV_8UC1 of the same size, ≥ 128 = shadow expected.
// Throws std::invalid_argument when the sizes or types do not fit.
ShadowDetection detect_shadow(const cv::Mat& bgr, const cv::Mat& estimate,
                              const DetectionParams& params = {});

// ρ_c over a hard mask (255 = shadow): mean of each channel inside over outside; 1 where a
// side is empty or the outside mean is 0. A non-empty `region` (CV_8UC1, non-zero = counted)
// limits both sides to one surface, so each material gets its own ρ.
std::array<double, 3> shadow_scale(const cv::Mat& bgr, const cv::Mat& hard_mask,
                                   const cv::Mat& region = {});

// The soft quadratic border: the mask's coverage of a (2·`border_px`+1)² box (a linear ramp
// across the edge) through a quadratic ease at both ends, so the value falls from 255 to 0
// over 2·`border_px`+1 pixels.
cv::Mat soften_border(const cv::Mat& hard_mask, int border_px);

}  // namespace hatchlight::mr
