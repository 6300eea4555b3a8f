#pragma once
// Points spread evenly over a disc light: the Hammersley set (i + ½)/N, radical-inverse(i) —
// stratified in both axes for any N, not only squares — mapped to the disc by Shirley and
// Chiu's concentric map (area-preserving, so strata of the square stay strata of the disc).
// The reference keeps its own jittered copy (render/reference is not a technique dependency).
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::shadows {

// `count` points in the unit disc, deterministic.
std::vector<glm::vec2> stratified_disc_points(int count);

}  // namespace hatchlight::shadows
