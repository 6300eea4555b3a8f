#pragma once
// The shape of an area light, shared by the technique that samples it
// (shadows/area_light_technique) and the exact reference (reference/light_visibility): where
// a point of the unit square lands on the light. Header-only so that each side compiles it
// with its own floating-point flags (the reference forbids contraction).
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>

namespace hatchlight::scene {

enum class AreaShape { Disc, Rectangle };

// [0,1)² → unit disc by Shirley and Chiu's concentric map: area-preserving and low-distortion,
// so strata of the square stay strata of the disc.
inline glm::vec2 concentric_disc(glm::vec2 unit_square) {
  const glm::vec2 p = 2.0f * unit_square - 1.0f;
  if (p.x == 0.0f && p.y == 0.0f) return glm::vec2(0.0f);
  constexpr float kQuarterPi = std::numbers::pi_v<float> / 4.0f;
  float radius, angle;
  if (std::abs(p.x) > std::abs(p.y)) {
    radius = p.x;
    angle = kQuarterPi * (p.y / p.x);
  } else {
    radius = p.y;
    angle = 2.0f * kQuarterPi - kQuarterPi * (p.x / p.y);
  }
  return radius * glm::vec2(std::cos(angle), std::sin(angle));
}

// A point of the light in units of light.radius: on the unit disc, or on the rectangle
// [−1, 1] × [−1/aspect, 1/aspect] (half its width is light.radius).
inline glm::vec2 area_light_point(AreaShape shape, float aspect, glm::vec2 unit_square) {
  if (shape == AreaShape::Disc) return concentric_disc(unit_square);
  return (2.0f * unit_square - 1.0f) * glm::vec2(1.0f, 1.0f / aspect);
}

// Two unit vectors spanning the plane perpendicular to unit `n`, the light's face, without a
// branch on a chosen axis (Duff et al., JCGT 2017): the light turns continuously with `n`.
inline void perpendicular_basis(const glm::vec3& n, glm::vec3& tangent, glm::vec3& bitangent) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  tangent = glm::vec3(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  bitangent = glm::vec3(b, sign + n.y * n.y * a, -n.y);
}

}  // namespace hatchlight::scene
