#pragma once
// Stratified samples over a disc: N×N jittered strata of the unit square, mapped to the disc
// by Shirley and Chiu's concentric map (area-preserving and low-distortion, so strata stay
// strata on the disc).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::reference {

// [0,1)² → unit disc.
glm::vec2 concentric_disc(glm::vec2 unit_square);

// `strata_per_axis`² points on the unit disc, one jittered point per stratum. The jitter is a
// pure function of `seed`, so an image is the same whatever thread computes which pixel.
std::vector<glm::vec2> stratified_disc_samples(int strata_per_axis, uint64_t seed);

}  // namespace hatchlight::reference
