#include "mr/shadow_metrics.h"

#include <stdexcept>

namespace hatchlight::mr {

MaskScore score_mask(const cv::Mat& mask, const cv::Mat& truth) {
  if (mask.size() != truth.size() || mask.type() != CV_8UC1 || truth.type() != CV_8UC1) {
    throw std::invalid_argument("score_mask: masks must be 8-bit single-channel and the same size");
  }
  const cv::Mat detected = mask >= 128;
  const cv::Mat shadow = truth >= 128;
  const double positives = cv::countNonZero(shadow);
  const double negatives = static_cast<double>(truth.total()) - positives;
  const double true_positives = cv::countNonZero(detected & shadow);
  const double true_negatives = cv::countNonZero(~detected & ~shadow);
  MaskScore score;
  score.shadow_recall = positives > 0 ? true_positives / positives : 1.0;
  score.lit_recall = negatives > 0 ? true_negatives / negatives : 1.0;
  score.ber = (1.0 - 0.5 * (score.shadow_recall + score.lit_recall)) * 100.0;
  return score;
}

}  // namespace hatchlight::mr
