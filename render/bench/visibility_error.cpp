#include "bench/visibility_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace hatchlight::bench {

VisibilityError compare_visibility(std::span<const float> tested, std::span<const float> exact) {
  if (tested.size() != exact.size()) {
    throw std::invalid_argument("compare_visibility: images of different sizes");
  }
  VisibilityError error;
  std::vector<float> absolute;
  absolute.reserve(tested.size());
  double sum = 0.0;
  for (size_t p = 0; p < tested.size(); ++p) {
    const bool finite = std::isfinite(tested[p]);
    error.non_finite_px += !finite;
    if (exact[p] < 0.0f || (finite && tested[p] < 0.0f)) continue;
    const float difference = finite ? std::abs(tested[p] - exact[p]) : 1.0f;
    absolute.push_back(difference);
    sum += difference;
    error.mismatched_px += difference > kHardMismatchThreshold;
  }
  error.compared_px = absolute.size();
  if (absolute.empty()) return error;
  error.mismatch_fraction = double(error.mismatched_px) / double(absolute.size());
  error.mean_abs_error = sum / double(absolute.size());
  // Nearest rank: the smallest value with at least 95 % of the errors at or below it.
  const size_t rank = size_t(std::ceil(0.95 * double(absolute.size()))) - 1;
  std::nth_element(absolute.begin(), absolute.begin() + std::ptrdiff_t(rank), absolute.end());
  error.p95_abs_error = absolute[rank];
  return error;
}

}  // namespace hatchlight::bench
