#pragma once
// Weights of a sampled, normalised 1D Gaussian for separable blurs. Pure.
#include <vector>

namespace hatchlight::npr {

// weights[0] is the centre, weights[i] the taps at ±i; radius = ceil(3 sigma); the centre
// plus both sides sum to 1. Throws std::invalid_argument unless 0 < sigma_px <= 32.
std::vector<float> gaussian_half_kernel(float sigma_px);

}  // namespace hatchlight::npr
