#include "npr/gaussian_kernel.h"

#include <cmath>
#include <stdexcept>

namespace hatchlight::npr {

std::vector<float> gaussian_half_kernel(float sigma_px) {
  if (!(sigma_px > 0.0f && sigma_px <= 32.0f)) {
    throw std::invalid_argument("gaussian_half_kernel: sigma must be in (0, 32] px");
  }
  const int radius = int(std::ceil(3.0f * sigma_px));
  std::vector<float> weights(std::size_t(radius) + 1);
  double total = 0.0;
  for (int i = 0; i <= radius; ++i) {
    weights[std::size_t(i)] = std::exp(-0.5f * float(i * i) / (sigma_px * sigma_px));
    total += (i == 0 ? 1.0 : 2.0) * weights[std::size_t(i)];
  }
  for (float& w : weights) w = float(w / total);
  return weights;
}

}  // namespace hatchlight::npr
