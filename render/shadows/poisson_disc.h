#pragma once
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::shadows {

// The most taps a filtering technique takes per pixel (the range of pcf.taps and
// pcss.*_samples, render/control/vocabulary.cpp).
constexpr int kMaxPoissonTaps = 64;

// `count` points in the unit disc, each at least a near-maximal distance from the others
// (best-candidate dart throwing), deterministic for a seed. Shared by the filtering techniques.
std::vector<glm::vec2> poisson_disc(int count, uint32_t seed = 7u);

}  // namespace hatchlight::shadows
