#pragma once
// Does the ink reproduce the tone it was asked for? The eye reads hatching as grey at the
// scale of a few strokes, so both the rendered tone and the target are blurred by the same
// Gaussian of a few stroke spacings before they are compared: the comparison measures tone,
// not where single strokes lie, and a shadow's edge (a step in the target) counts only as
// much as the blur smears it in both. Blurs are normalised over the surface pixels
// (background does not bleed in at silhouettes). Pure CPU (OpenCV imgproc); no GL.
#include <cstdint>
#include <span>
#include <vector>

#include "npr/ink_tone.h"

namespace hatchlight::npr {

struct ToneBin {
  float target_from = 0.0f;  // bins are [from, to) of the blurred target tone
  float target_to = 0.0f;
  std::size_t pixels = 0;
  double rmse = 0.0;
  double bias = 0.0;  // mean(rendered - target): > 0 too light, < 0 too dark
};

struct ToneReport {
  std::size_t pixels = 0;
  double rmse = 0.0;
  double bias = 0.0;
  std::vector<ToneBin> bins;  // ten bins of 0.1
};

// `rendered` and `target` are width x height, same layout; target < 0 marks background
// (not compared, not blurred in). sigma_px > 0.
ToneReport compare_tone(std::span<const float> rendered, std::span<const float> target, int width,
                        int height, double sigma_px);

}  // namespace hatchlight::npr
