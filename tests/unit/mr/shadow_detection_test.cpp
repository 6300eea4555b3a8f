// Real-shadow detection: the metric, the soft border, ρ, and detection on a generated photo
// with a known shadow (the truth) and a displaced estimate.
#include <gtest/gtest.h>

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "mr/shadow_detection.h"
#include "mr/shadow_metrics.h"

namespace hatchlight::mr {
namespace {

TEST(ShadowMetrics, BalancedErrorRateCountsBothClasses) {
  cv::Mat truth = cv::Mat::zeros(10, 10, CV_8UC1);
  truth(cv::Rect(0, 0, 5, 10)).setTo(255);  // 50 shadow, 50 lit
  EXPECT_DOUBLE_EQ(score_mask(truth, truth).ber, 0.0);
  EXPECT_DOUBLE_EQ(score_mask(~truth, truth).ber, 100.0);
  cv::Mat half = cv::Mat::zeros(10, 10, CV_8UC1);
  half(cv::Rect(0, 0, 5, 5)).setTo(255);  // finds half the shadow, no false alarms
  const MaskScore score = score_mask(half, truth);
  EXPECT_DOUBLE_EQ(score.shadow_recall, 0.5);
  EXPECT_DOUBLE_EQ(score.lit_recall, 1.0);
  EXPECT_DOUBLE_EQ(score.ber, 25.0);
  EXPECT_THROW(score_mask(half, cv::Mat::zeros(5, 5, CV_8UC1)), std::invalid_argument);
}

TEST(SoftBorder, FallsQuadraticallyFromShadowToLitAcrossTheEdge) {
  cv::Mat hard = cv::Mat::zeros(1, 40, CV_8UC1);
  hard(cv::Rect(0, 0, 20, 1)).setTo(255);
  // A 1-row image: distances run along the row; rows above/below do not exist.
  cv::Mat tall;
  cv::repeat(hard, 40, 1, tall);
  const cv::Mat soft = soften_border(tall, 4);
  const std::uint8_t* row = soft.ptr<std::uint8_t>(20);
  EXPECT_EQ(row[5], 255);
  EXPECT_EQ(row[35], 0);
  for (int x = 14; x < 26; ++x) EXPECT_GE(row[x], row[x + 1]) << "x=" << x;
  // Half-way at the edge: pixels 19 (inside) and 20 (outside) straddle 128.
  EXPECT_GT(row[19], 128);
  EXPECT_LT(row[20], 128);
  EXPECT_GT(row[19], 0);
  // The ramp is 2·4+1 = 9 px wide (x = 16…23); quadratic ease at its ends: the last grey
  // pixel covers 1/9 of its box, so 2·(1/9)² · 255 ≈ 6, and 255 − 6 at the first.
  EXPECT_EQ(row[15], 255);
  EXPECT_NEAR(row[16], 249, 1);
  EXPECT_NEAR(row[23], 6, 1);
  EXPECT_EQ(row[24], 0);
}

// A lit floor with a wood-like texture; the shadow darkens each channel by its own factor.
struct GeneratedPhoto {
  cv::Mat bgr;
  cv::Mat truth;
};

GeneratedPhoto generated_photo(std::array<double, 3> rho_bgr) {
  GeneratedPhoto photo;
  photo.bgr.create(240, 320, CV_8UC3);
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      const double grain = 12.0 * std::sin(0.21 * x + 0.05 * y) + 6.0 * std::sin(0.9 * y);
      photo.bgr.at<cv::Vec3b>(y, x) = cv::Vec3b(cv::saturate_cast<std::uint8_t>(120 + grain),
                                                cv::saturate_cast<std::uint8_t>(150 + grain),
                                                cv::saturate_cast<std::uint8_t>(190 + grain));
    }
  }
  photo.truth = cv::Mat::zeros(240, 320, CV_8UC1);
  const std::vector<cv::Point> shape = {{90, 60}, {230, 80}, {250, 190}, {120, 200}, {70, 130}};
  cv::fillPoly(photo.truth, std::vector<std::vector<cv::Point>>{shape}, 255);
  for (int y = 0; y < 240; ++y) {
    for (int x = 0; x < 320; ++x) {
      if (!photo.truth.at<std::uint8_t>(y, x)) continue;
      cv::Vec3b& p = photo.bgr.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c) p[c] = cv::saturate_cast<std::uint8_t>(p[c] * rho_bgr[c]);
    }
  }
  return photo;
}

cv::Mat shifted(const cv::Mat& mask, int dx, int dy) {
  cv::Mat out;
  const cv::Mat m = (cv::Mat_<double>(2, 3) << 1, 0, dx, 0, 1, dy);
  cv::warpAffine(mask, out, m, mask.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  return out;
}

TEST(ShadowScale, IsTheRatioOfChannelMeans) {
  const GeneratedPhoto photo = generated_photo({0.45, 0.5, 0.6});
  const std::array<double, 3> rho = shadow_scale(photo.bgr, photo.truth);
  EXPECT_NEAR(rho[0], 0.45, 0.01);
  EXPECT_NEAR(rho[1], 0.5, 0.01);
  EXPECT_NEAR(rho[2], 0.6, 0.01);
}

TEST(DetectShadow, RecoversAShadowFromAnEstimateTwelvePixelsOff) {
  const GeneratedPhoto photo = generated_photo({0.45, 0.5, 0.6});
  const cv::Mat estimate = shifted(photo.truth, 12, -5);
  const ShadowDetection detection = detect_shadow(photo.bgr, estimate);
  const double before = score_mask(estimate, photo.truth).ber;
  const double after = score_mask(detection.mask, photo.truth).ber;
  std::printf(
      "generated photo: BER estimate %.2f %% → detected %.2f %%; rho b %.3f g %.3f r %.3f\n",
      before, after, detection.rho_bgr[0], detection.rho_bgr[1], detection.rho_bgr[2]);
  EXPECT_LT(after, 1.0);
  EXPECT_LT(after, before / 4.0);
  EXPECT_NEAR(detection.rho_bgr[0], 0.45, 0.03);
  EXPECT_NEAR(detection.rho_bgr[2], 0.6, 0.03);
  // The soft border is grey, the rest black or white.
  int grey = 0;
  for (int y = 0; y < detection.mask.rows; ++y) {
    for (int x = 0; x < detection.mask.cols; ++x)
      grey += detection.mask.at<std::uint8_t>(y, x) % 255 != 0;
  }
  EXPECT_GT(grey, 100);
}

TEST(DetectShadow, EmptyEstimateFindsNoShadow) {
  const GeneratedPhoto photo = generated_photo({0.5, 0.5, 0.5});
  const ShadowDetection detection =
      detect_shadow(photo.bgr, cv::Mat::zeros(photo.bgr.size(), CV_8UC1));
  EXPECT_EQ(detection.shadow_px, 0);
  EXPECT_EQ(cv::countNonZero(detection.mask), 0);
}

TEST(DetectShadow, RejectsMismatchedInputs) {
  const cv::Mat photo(10, 10, CV_8UC3, cv::Scalar::all(100));
  EXPECT_THROW(detect_shadow(photo, cv::Mat::zeros(5, 10, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(detect_shadow(photo, cv::Mat::zeros(10, 10, CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(detect_shadow(cv::Mat(), cv::Mat()), std::invalid_argument);
}

}  // namespace
}  // namespace hatchlight::mr
