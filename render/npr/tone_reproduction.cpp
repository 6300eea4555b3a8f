#include "npr/tone_reproduction.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace hatchlight::npr {
namespace {

cv::Mat gaussian_blur(const cv::Mat& image, double sigma_px) {
  cv::Mat blurred;
  cv::GaussianBlur(image, blurred, cv::Size(0, 0), sigma_px, sigma_px, cv::BORDER_CONSTANT);
  return blurred;
}

// Gaussian blur of `values` over the pixels where `weight` is 1, divided by the blurred
// weight, `blurred_weight` (normalised convolution; the weight's blur is shared by both images).
cv::Mat masked_blur(const cv::Mat& values, const cv::Mat& weight, const cv::Mat& blurred_weight,
                    double sigma_px) {
  return gaussian_blur(values.mul(weight), sigma_px) / blurred_weight;
}

}  // namespace

ToneReport compare_tone(std::span<const float> rendered, std::span<const float> target, int width,
                        int height, double sigma_px) {
  const std::size_t count = std::size_t(width) * std::size_t(height);
  if (rendered.size() != count || target.size() != count || !(sigma_px > 0.0)) {
    throw std::invalid_argument("compare_tone: images must be width x height, sigma > 0");
  }
  cv::Mat rendered_mat(height, width, CV_32F), target_mat(height, width, CV_32F);
  cv::Mat weight(height, width, CV_32F);
  for (std::size_t i = 0; i < count; ++i) {
    const bool surface = target[i] >= 0.0f;
    weight.at<float>(int(i)) = surface ? 1.0f : 0.0f;
    rendered_mat.at<float>(int(i)) = surface ? rendered[i] : 0.0f;
    target_mat.at<float>(int(i)) = surface ? target[i] : 0.0f;
  }
  const cv::Mat blurred_weight = cv::max(gaussian_blur(weight, sigma_px), 1e-6);
  const cv::Mat rendered_blur = masked_blur(rendered_mat, weight, blurred_weight, sigma_px);
  const cv::Mat target_blur = masked_blur(target_mat, weight, blurred_weight, sigma_px);

  ToneReport report;
  constexpr int kBins = 10;
  std::vector<double> squared(kBins, 0.0), signed_sum(kBins, 0.0);
  report.bins.resize(kBins);
  double all_squared = 0.0, all_signed = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    if (target[i] < 0.0f) continue;
    const double t = target_blur.at<float>(int(i));
    const double error = double(rendered_blur.at<float>(int(i))) - t;
    const int bin = std::clamp(int(std::floor(t * kBins)), 0, kBins - 1);
    ++report.bins[std::size_t(bin)].pixels;
    squared[std::size_t(bin)] += error * error;
    signed_sum[std::size_t(bin)] += error;
    all_squared += error * error;
    all_signed += error;
    ++report.pixels;
  }
  for (int b = 0; b < kBins; ++b) {
    ToneBin& bin = report.bins[std::size_t(b)];
    bin.target_from = float(b) / kBins;
    bin.target_to = float(b + 1) / kBins;
    if (bin.pixels == 0) continue;
    bin.rmse = std::sqrt(squared[std::size_t(b)] / double(bin.pixels));
    bin.bias = signed_sum[std::size_t(b)] / double(bin.pixels);
  }
  if (report.pixels > 0) {
    report.rmse = std::sqrt(all_squared / double(report.pixels));
    report.bias = all_signed / double(report.pixels);
  }
  return report;
}

}  // namespace hatchlight::npr
