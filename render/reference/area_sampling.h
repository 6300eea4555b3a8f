#pragma once
// Stratified samples over an area light: N×N jittered strata of the unit square, mapped onto
// the light's shape (scene/light_shape.h; the disc by the concentric map, area-preserving, so
// strata stay strata).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/light_shape.h"

namespace hatchlight::reference {

// `strata_per_axis`² points of the light's shape in units of its radius, one jittered point per
// stratum. The jitter is a pure function of `seed`, so an image is the same whatever thread
// computes which pixel.
std::vector<glm::vec2> stratified_area_samples(scene::AreaShape shape, float aspect,
                                               int strata_per_axis, uint64_t seed);

}  // namespace hatchlight::reference
