// Evaluation on real photos with hand-labelled shadow masks (../shared/data/shadows, read in
// place): estimates are made by perturbing the true mask as an approximate geometric model
// would (shifted 4–12 px, dilated or eroded, blurred); the balanced error rate of the
// estimate and of the detected mask is printed per case, and the detector must lower it on
// average.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "mr/shadow_detection.h"
#include "mr/shadow_metrics.h"

namespace hatchlight::mr {
namespace {

namespace fs = std::filesystem;

const fs::path kDataDir = fs::path(HATCHLIGHT_SHARED_DATA_DIR) / "shadows";

cv::Mat perturbed(const cv::Mat& truth, std::mt19937& rng, int variant) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI);
  std::uniform_real_distribution<double> distance(4.0, 12.0);
  const double a = angle(rng);
  const double d = distance(rng);
  const cv::Mat move = (cv::Mat_<double>(2, 3) << 1, 0, std::round(d * std::cos(a)), 0, 1,
                        std::round(d * std::sin(a)));
  cv::Mat estimate;
  cv::warpAffine(truth, estimate, move, truth.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, 0);
  std::uniform_int_distribution<int> radius(2, 6);
  const int r = radius(rng);
  const cv::Mat disc = cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * r + 1, 2 * r + 1});
  if (variant % 2 == 0) {
    cv::dilate(estimate, estimate, disc);
  } else {
    cv::erode(estimate, estimate, disc);
  }
  std::uniform_real_distribution<double> sigma(1.5, 4.0);
  cv::GaussianBlur(estimate, estimate, cv::Size(0, 0), sigma(rng));
  return estimate;
}

TEST(ShadowEvaluation, DetectorLowersTheBalancedErrorRateOnRealPhotos) {
  if (!fs::is_directory(kDataDir / "images") || !fs::is_directory(kDataDir / "masks")) {
    GTEST_SKIP() << kDataDir.string() << " not present: no real photos to evaluate on";
  }
  std::vector<fs::path> images;
  for (const fs::directory_entry& entry : fs::directory_iterator(kDataDir / "images")) {
    if (entry.path().extension() == ".jpg") images.push_back(entry.path());
  }
  std::sort(images.begin(), images.end());
  ASSERT_FALSE(images.empty());
  std::mt19937 rng(20261213);
  constexpr int kEstimatesPerImage = 4;
  double sum_estimate = 0.0;
  double sum_detected = 0.0;
  int cases = 0;
  int improved = 0;
  for (const fs::path& image_path : images) {
    const fs::path mask_path = kDataDir / "masks" / (image_path.stem().string() + ".png");
    const cv::Mat photo = cv::imread(image_path.string(), cv::IMREAD_COLOR);
    const cv::Mat truth = cv::imread(mask_path.string(), cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(photo.empty()) << image_path;
    ASSERT_FALSE(truth.empty()) << mask_path;
    ASSERT_EQ(photo.size(), truth.size()) << image_path;
    const cv::Mat binary_truth = truth >= 128;
    for (int k = 0; k < kEstimatesPerImage; ++k) {
      const cv::Mat estimate = perturbed(binary_truth, rng, k);
      const ShadowDetection detection = detect_shadow(photo, estimate);
      const double before = score_mask(estimate, truth).ber;
      const double after = score_mask(detection.mask, truth).ber;
      std::printf("%-45s %s  BER estimate %6.2f %%  detected %6.2f %%  rho r %.2f g %.2f b %.2f\n",
                  image_path.filename().c_str(), k % 2 == 0 ? "dilated" : "eroded ", before, after,
                  detection.rho_bgr[2], detection.rho_bgr[1], detection.rho_bgr[0]);
      sum_estimate += before;
      sum_detected += after;
      improved += after < before;
      ++cases;
    }
  }
  const double mean_estimate = sum_estimate / cases;
  const double mean_detected = sum_detected / cases;
  std::printf(
      "mean BER over %d estimates: estimate %.2f %%, detected %.2f %% (%d of %d improved)\n", cases,
      mean_estimate, mean_detected, improved, cases);
  EXPECT_LT(mean_detected, mean_estimate);
}

}  // namespace
}  // namespace hatchlight::mr
