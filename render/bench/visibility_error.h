#pragma once
// How far a technique's visibility is from the exact reference, on the same pixels (both
// rows bottom to top, 1 lit … 0 shadowed, −1 where no surface is). Pure.
#include <cstddef>
#include <span>

namespace hatchlight::bench {

// A pixel counts as wrong for a hard light when its visibility is off by more than this.
inline constexpr float kHardMismatchThreshold = 0.5f;

struct VisibilityError {
  size_t compared_px = 0;    // surface pixels in both images (every surface receives or reads 1)
  size_t non_finite_px = 0;  // NaN or ±Inf in the tested image, anywhere
  size_t mismatched_px = 0;  // |tested − exact| > kHardMismatchThreshold
  double mismatch_fraction = 0.0;  // mismatched_px / compared_px (hard lights)
  double mean_abs_error = 0.0;     // soft lights
  double p95_abs_error = 0.0;
};

// Pixels where either image has no surface (a silhouette rasterised one pixel over) are not
// compared; a non-finite tested value is counted, and compared as the worst error (1).
VisibilityError compare_visibility(std::span<const float> tested, std::span<const float> exact);

}  // namespace hatchlight::bench
