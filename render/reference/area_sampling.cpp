#include "reference/area_sampling.h"

namespace hatchlight::reference {
namespace {

// SplitMix64 (Steele, Lea, Flood 2014): tiny, seedable, and good enough for jitter.
uint64_t split_mix(uint64_t& state) {
  uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in [0, 1): the top 24 bits, so the float never rounds up to 1.
float unit_float(uint64_t& state) { return float(split_mix(state) >> 40) * 0x1.0p-24f; }

}  // namespace

std::vector<glm::vec2> stratified_area_samples(scene::AreaShape shape, float aspect,
                                               int strata_per_axis, uint64_t seed) {
  std::vector<glm::vec2> samples;
  samples.reserve(size_t(strata_per_axis) * size_t(strata_per_axis));
  uint64_t state = seed;
  const float stratum = 1.0f / float(strata_per_axis);
  for (int row = 0; row < strata_per_axis; ++row) {
    for (int column = 0; column < strata_per_axis; ++column) {
      const float u = (float(column) + unit_float(state)) * stratum;
      const float v = (float(row) + unit_float(state)) * stratum;
      samples.push_back(scene::area_light_point(
          shape, aspect, glm::min(glm::vec2(u, v), glm::vec2(1.0f - 0x1.0p-24f))));
    }
  }
  return samples;
}

}  // namespace hatchlight::reference
