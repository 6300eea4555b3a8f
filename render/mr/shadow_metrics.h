#pragma once
// Balanced error rate of a shadow mask against the truth, the measure of the shadow
// detection literature: BER = (1 − ½ (TP/Np + TN/Nn)) · 100, masks thresholded at 128. Pure.
#include <opencv2/core.hpp>

namespace hatchlight::mr {

struct MaskScore {
  double ber = 0.0;            // percent; 0 perfect, 50 chance
  double shadow_recall = 0.0;  // TP / Np
  double lit_recall = 0.0;     // TN / Nn
};

// Both CV_8UC1 and the same size; a class absent from the truth counts as fully recalled.
MaskScore score_mask(const cv::Mat& mask, const cv::Mat& truth);

}  // namespace hatchlight::mr
