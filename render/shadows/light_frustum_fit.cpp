#include "shadows/light_frustum_fit.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace hatchlight::shadows {
namespace {

constexpr float kWidestHalfAngleDeg = 60.0f;

glm::vec3 up_for(const glm::vec3& forward) {
  return std::abs(forward.y) < 0.99f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
}

// Depth range of the box along `forward` from `origin`.
void depth_range(const scene::Aabb& box, const glm::vec3& origin, const glm::vec3& forward,
                 float& nearest, float& farthest) {
  for (int corner = 0; corner < 8; ++corner) {
    glm::vec3 p((corner & 1) ? box.max_m.x : box.min_m.x, (corner & 2) ? box.max_m.y : box.min_m.y,
                (corner & 4) ? box.max_m.z : box.min_m.z);
    float depth = glm::dot(p - origin, forward);
    nearest = std::min(nearest, depth);
    farthest = std::max(farthest, depth);
  }
}

}  // namespace

LightFrustum fit_light_frustum(const scene::LightPose& light, const scene::Aabb& casters,
                               const scene::Aabb& receivers, int map_size_texels) {
  LightFrustum frustum;
  const glm::vec3 centre = casters.centre();
  const float radius_m = std::max(casters.radius_m(), 1e-4f);
  if (light.type == scene::LightType::Point) {
    frustum.perspective = true;
    glm::vec3 offset = centre - light.position_m;
    float distance_m = glm::length(offset);
    glm::vec3 forward = distance_m > 1e-6f ? offset / distance_m : glm::vec3(0, -1, 0);
    float half_angle = glm::radians(kWidestHalfAngleDeg);
    if (distance_m > radius_m) {
      half_angle = std::min(half_angle, std::asin(radius_m / distance_m));
    }
    float nearest = distance_m - radius_m, farthest = distance_m + radius_m;
    depth_range(receivers, light.position_m, forward, nearest, farthest);
    // Nothing behind the light matters; keep near/far ≤ 1e5 for depth precision.
    frustum.far_m = std::max(farthest, 1e-3f) * 1.01f;
    frustum.near_m = std::max(distance_m - radius_m, frustum.far_m * 1e-5f);
    frustum.view = glm::lookAt(light.position_m, light.position_m + forward, up_for(forward));
    frustum.projection = glm::perspective(2.0f * half_angle, 1.0f, frustum.near_m, frustum.far_m);
    frustum.texel_m_at_unit_distance = 2.0f * std::tan(half_angle) / float(map_size_texels);
  } else {
    frustum.perspective = false;
    glm::vec3 forward = glm::normalize(light.direction);
    glm::vec3 eye = centre - forward * (radius_m * 2.0f);
    float nearest = radius_m, farthest = 3.0f * radius_m;
    depth_range(receivers, eye, forward, nearest, farthest);
    frustum.near_m = std::max(nearest, 0.0f);
    frustum.far_m = std::max(farthest, frustum.near_m + 1e-3f);
    frustum.view = glm::lookAt(eye, eye + forward, up_for(forward));
    frustum.projection =
        glm::ortho(-radius_m, radius_m, -radius_m, radius_m, frustum.near_m, frustum.far_m);
    frustum.texel_m_at_unit_distance = 2.0f * radius_m / float(map_size_texels);
  }
  frustum.view_projection = frustum.projection * frustum.view;
  return frustum;
}

}  // namespace hatchlight::shadows
