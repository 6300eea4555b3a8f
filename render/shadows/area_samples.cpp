#include "shadows/area_samples.h"

#include <cstdint>

namespace hatchlight::shadows {
namespace {

// Van der Corput radical inverse in base 2: the bits of i mirrored about the binary point.
float radical_inverse(uint32_t i) {
  i = (i << 16u) | (i >> 16u);
  i = ((i & 0x55555555u) << 1u) | ((i & 0xAAAAAAAAu) >> 1u);
  i = ((i & 0x33333333u) << 2u) | ((i & 0xCCCCCCCCu) >> 2u);
  i = ((i & 0x0F0F0F0Fu) << 4u) | ((i & 0xF0F0F0F0u) >> 4u);
  i = ((i & 0x00FF00FFu) << 8u) | ((i & 0xFF00FF00u) >> 8u);
  return float(double(i) / 4294967296.0);
}

}  // namespace

std::vector<glm::vec2> stratified_area_points(scene::AreaShape shape, float aspect, int count) {
  std::vector<glm::vec2> points;
  points.reserve(size_t(count));
  for (int i = 0; i < count; ++i) {
    points.push_back(scene::area_light_point(
        shape, aspect, {(float(i) + 0.5f) / float(count), radical_inverse(uint32_t(i))}));
  }
  return points;
}

}  // namespace hatchlight::shadows
