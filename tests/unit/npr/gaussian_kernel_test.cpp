// The separable blur's weights: normalised, decreasing, 3 sigma wide, the right spread.
#include <gtest/gtest.h>

#include <cmath>

#include "npr/gaussian_kernel.h"

namespace hatchlight::npr {
namespace {

TEST(GaussianKernel, NormalisedDecreasingAndOfTheRightSpread) {
  for (float sigma : {0.5f, 1.0f, 4.0f, 10.0f}) {
    const std::vector<float> w = gaussian_half_kernel(sigma);
    EXPECT_EQ(w.size(), std::size_t(std::ceil(3.0f * sigma)) + 1);
    double sum = w[0], variance = 0.0;
    for (std::size_t i = 1; i < w.size(); ++i) {
      EXPECT_LT(w[i], w[i - 1]);
      sum += 2.0 * w[i];
      variance += 2.0 * w[i] * double(i * i);
    }
    EXPECT_NEAR(sum, 1.0, 1e-6) << sigma;
    if (sigma >= 1.0f) {
      EXPECT_NEAR(std::sqrt(variance), sigma, 0.03 * sigma) << sigma;
    }
  }
  EXPECT_THROW(gaussian_half_kernel(0.0f), std::invalid_argument);
  EXPECT_THROW(gaussian_half_kernel(std::nanf("")), std::invalid_argument);
}

}  // namespace
}  // namespace hatchlight::npr
