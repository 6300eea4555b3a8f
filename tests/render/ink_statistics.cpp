#include "ink_statistics.h"

#include <algorithm>
#include <cmath>

namespace hatchlight::testing {
namespace {

constexpr float kInkedThreshold = 0.5f;

}  // namespace

double normalised_autocorrelation(const InkImage& image, int dx, int dy) {
  const int x_begin = std::max(0, -dx), x_end = std::min(image.width, image.width - dx);
  const int y_begin = std::max(0, -dy), y_end = std::min(image.height, image.height - dy);
  double n = 0.0, sum_a = 0.0, sum_b = 0.0, sum_aa = 0.0, sum_bb = 0.0, sum_ab = 0.0;
  for (int y = y_begin; y < y_end; ++y)
    for (int x = x_begin; x < x_end; ++x) {
      const double a = image.at(x, y), b = image.at(x + dx, y + dy);
      n += 1.0;
      sum_a += a;
      sum_b += b;
      sum_aa += a * a;
      sum_bb += b * b;
      sum_ab += a * b;
    }
  if (n < 2.0) return 0.0;
  const double covariance = sum_ab / n - (sum_a / n) * (sum_b / n);
  const double variance_a = sum_aa / n - (sum_a / n) * (sum_a / n);
  const double variance_b = sum_bb / n - (sum_b / n) * (sum_b / n);
  const double denominator = std::sqrt(variance_a * variance_b);
  return denominator > 0.0 ? covariance / denominator : 0.0;
}

double peak_autocorrelation_near(const InkImage& image, glm::vec2 displacement_px) {
  const int x0 = int(std::floor(displacement_px.x)), y0 = int(std::floor(displacement_px.y));
  double peak = -1.0;
  for (int dy = y0 - 1; dy <= y0 + 2; ++dy)
    for (int dx = x0 - 1; dx <= x0 + 2; ++dx)
      if (std::abs(float(dx) - displacement_px.x) <= 1.0f &&
          std::abs(float(dy) - displacement_px.y) <= 1.0f)
        peak = std::max(peak, normalised_autocorrelation(image, dx, dy));
  return peak;
}

InkRuns ink_runs_along_x(const InkImage& image) {
  std::vector<int> lengths;
  for (int y = 0; y < image.height; ++y) {
    int start = -1;
    for (int x = 0; x <= image.width; ++x) {
      const bool inked = x < image.width && image.at(x, y) >= kInkedThreshold;
      if (inked && start < 0) start = x;
      if (!inked && start >= 0) {
        if (start > 0 && x < image.width) lengths.push_back(x - start);
        start = -1;
      }
    }
  }
  std::size_t run_starts = 0;
  for (int x = 0; x < image.width; ++x)
    for (int y = 1; y < image.height; ++y)
      run_starts += image.at(x, y) >= kInkedThreshold && image.at(x, y - 1) < kInkedThreshold;
  InkRuns runs;
  runs.runs = lengths.size();
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2),
                     lengths.end());
    runs.median_run_px = lengths[lengths.size() / 2];
  }
  const double pixels = double(image.width) * double(image.height - 1);
  runs.line_spacing_px = run_starts == 0 ? double(image.height) : pixels / double(run_starts);
  return runs;
}

}  // namespace hatchlight::testing
