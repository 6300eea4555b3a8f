#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "bench/visibility_error.h"

namespace hatchlight::bench {
namespace {

TEST(VisibilityError, IdenticalImagesHaveNoError) {
  const std::vector<float> image = {1.0f, 0.0f, 0.25f, -1.0f};
  const VisibilityError e = compare_visibility(image, image);
  EXPECT_EQ(e.compared_px, 3u);
  EXPECT_EQ(e.mismatched_px, 0u);
  EXPECT_DOUBLE_EQ(e.mean_abs_error, 0.0);
  EXPECT_DOUBLE_EQ(e.p95_abs_error, 0.0);
}

TEST(VisibilityError, CountsHardMismatchesAboveHalf) {
  // Errors 1, 0.5 (not above the threshold), 0.6, 0 over four surface pixels.
  const std::vector<float> exact = {1.0f, 1.0f, 0.0f, 0.0f, -1.0f};
  const std::vector<float> tested = {0.0f, 0.5f, 0.6f, 0.0f, -1.0f};
  const VisibilityError e = compare_visibility(tested, exact);
  EXPECT_EQ(e.compared_px, 4u);
  EXPECT_EQ(e.mismatched_px, 2u);
  EXPECT_DOUBLE_EQ(e.mismatch_fraction, 0.5);
  EXPECT_NEAR(e.mean_abs_error, (1.0 + 0.5 + 0.6) / 4.0, 1e-6);
  EXPECT_FLOAT_EQ(float(e.p95_abs_error), 1.0f);
}

TEST(VisibilityError, P95IsTheNearestRank) {
  std::vector<float> exact(100, 0.0f), tested(100);
  for (int i = 0; i < 100; ++i) tested[size_t(i)] = float(i + 1) / 100.0f;  // errors .01 … 1
  EXPECT_NEAR(compare_visibility(tested, exact).p95_abs_error, 0.95, 1e-6);
}

TEST(VisibilityError, SkipsPixelsWithoutASurfaceInEither) {
  const std::vector<float> exact = {-1.0f, 1.0f, 1.0f};
  const std::vector<float> tested = {0.0f, -1.0f, 1.0f};
  EXPECT_EQ(compare_visibility(tested, exact).compared_px, 1u);
}

TEST(VisibilityError, NonFiniteValuesAreCountedAndWorst) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> exact = {1.0f, 1.0f, -1.0f};
  const std::vector<float> tested = {nan, 1.0f, inf};
  const VisibilityError e = compare_visibility(tested, exact);
  EXPECT_EQ(e.non_finite_px, 2u);
  EXPECT_EQ(e.compared_px, 2u);
  EXPECT_EQ(e.mismatched_px, 1u);
  EXPECT_TRUE(std::isfinite(e.mean_abs_error));
}

TEST(VisibilityError, RejectsImagesOfDifferentSizes) {
  EXPECT_THROW(compare_visibility(std::vector<float>(3), std::vector<float>(4)),
               std::invalid_argument);
}

}  // namespace
}  // namespace hatchlight::bench
