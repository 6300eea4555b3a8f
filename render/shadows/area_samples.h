#pragma once
// Points spread evenly over an area light: the Hammersley set (i + ½)/N, radical-inverse(i) —
// stratified in both axes for any N, not only squares — mapped onto the light's shape
// (scene/light_shape.h). The reference jitters its own strata (reference/area_sampling.h).
#include <vector>

#include <glm/glm.hpp>

#include "scene/light_shape.h"

namespace hatchlight::shadows {

// `count` points of the light's shape in units of its radius, deterministic.
std::vector<glm::vec2> stratified_area_points(scene::AreaShape shape, float aspect, int count);

}  // namespace hatchlight::shadows
