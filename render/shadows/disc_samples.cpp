#include "shadows/disc_samples.h"

#include <cmath>
#include <cstdint>

#include <glm/gtc/constants.hpp>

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

glm::vec2 concentric_disc(glm::vec2 unit_square) {
  const glm::vec2 p = 2.0f * unit_square - 1.0f;
  if (p.x == 0.0f && p.y == 0.0f) return glm::vec2(0.0f);
  const float quarter_pi = glm::quarter_pi<float>();
  float r, angle;
  if (std::abs(p.x) > std::abs(p.y)) {
    r = p.x;
    angle = quarter_pi * (p.y / p.x);
  } else {
    r = p.y;
    angle = 2.0f * quarter_pi - quarter_pi * (p.x / p.y);
  }
  return r * glm::vec2(std::cos(angle), std::sin(angle));
}

}  // namespace

std::vector<glm::vec2> stratified_disc_points(int count) {
  std::vector<glm::vec2> points;
  points.reserve(size_t(count));
  for (int i = 0; i < count; ++i) {
    points.push_back(concentric_disc({(float(i) + 0.5f) / float(count), radical_inverse(uint32_t(i))}));
  }
  return points;
}

}  // namespace hatchlight::shadows
