#include "shadows/light_frustum_fit.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace hatchlight::shadows {
namespace {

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
  if (light.type != scene::LightType::Directional) {
    frustum.perspective = true;
    glm::vec3 offset = centre - light.position_m;
    float distance_m = glm::length(offset);
    glm::vec3 forward = distance_m > 1e-6f ? offset / distance_m : glm::vec3(0, -1, 0);
    float half_angle = glm::radians(kWidestSingleMapHalfAngleDeg);
    if (distance_m > radius_m) {
      half_angle = std::min(half_angle, std::asin(radius_m / distance_m));
    }
    const glm::vec3 to_receivers = receivers.centre() - light.position_m;
    const float receivers_distance_m = glm::length(to_receivers);
    if (receivers_distance_m > receivers.radius_m()) {
      const float receivers_half_angle = std::asin(receivers.radius_m() / receivers_distance_m);
      if (receivers_half_angle < half_angle) {
        forward = to_receivers / receivers_distance_m;
        half_angle = receivers_half_angle;
      }
    }
    // Outside a spot's cone nothing is lit, so nothing there needs a shadow.
    const float spot_half_angle = glm::radians(light.spot_half_angle_deg);
    if (light.type == scene::LightType::Spot && spot_half_angle < half_angle) {
      forward = glm::normalize(light.direction);
      half_angle = spot_half_angle;
    }
    float nearest = distance_m - radius_m, farthest = distance_m + radius_m;
    depth_range(receivers, light.position_m, forward, nearest, farthest);
    // Nothing behind the light matters; keep near/far ≤ 1e5 for depth precision.
    frustum.far_m = std::max(farthest, 1e-3f) * 1.01f;
    // Every caster inside the cone is at least this deep along its axis.
    frustum.near_m =
        std::max((distance_m - radius_m) * std::cos(half_angle), frustum.far_m * 1e-5f);
    frustum.view = glm::lookAt(light.position_m, light.position_m + forward, up_for(forward));
    frustum.projection = glm::perspective(2.0f * half_angle, 1.0f, frustum.near_m, frustum.far_m);
    frustum.texel_m_at_unit_distance = 2.0f * std::tan(half_angle) / float(map_size_texels);
  } else {
    frustum.perspective = false;
    glm::vec3 forward = glm::normalize(light.direction);
    // The box round the casters' sphere, or round the receivers in view where those are
    // smaller (a close-up); backed off along the light until every caster is in front.
    glm::vec3 box_centre = centre;
    float box_radius_m = radius_m;
    if (receivers.radius_m() < radius_m) {
      box_centre = receivers.centre();
      box_radius_m = std::max(receivers.radius_m(), 1e-4f);
    }
    float caster_nearest = 0.0f, caster_farthest = 0.0f;
    depth_range(casters, box_centre, forward, caster_nearest, caster_farthest);
    glm::vec3 eye = box_centre + forward * (caster_nearest - box_radius_m);
    float nearest = box_radius_m, farthest = box_radius_m;
    depth_range(casters, eye, forward, nearest, farthest);
    depth_range(receivers, eye, forward, nearest, farthest);
    frustum.near_m = std::max(nearest, 0.0f);
    frustum.far_m = std::max(farthest, frustum.near_m + 1e-3f);
    frustum.view = glm::lookAt(eye, eye + forward, up_for(forward));
    frustum.projection = glm::ortho(-box_radius_m, box_radius_m, -box_radius_m, box_radius_m,
                                    frustum.near_m, frustum.far_m);
    frustum.texel_m_at_unit_distance = 2.0f * box_radius_m / float(map_size_texels);
  }
  frustum.view_projection = frustum.projection * frustum.view;
  return frustum;
}

scene::Aabb receivers_in_view(const scene::Aabb& receivers, const glm::mat4& view_projection) {
  const glm::mat4 inverse = glm::inverse(view_projection);
  scene::Aabb frustum_box = scene::Aabb::empty();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec4 p =
        inverse * glm::vec4((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f,
                            (corner & 4) ? 1.0f : -1.0f, 1.0f);
    frustum_box.expand(glm::vec3(p) / p.w);
  }
  const scene::Aabb visible{glm::max(receivers.min_m, frustum_box.min_m),
                            glm::min(receivers.max_m, frustum_box.max_m)};
  const bool empty = glm::any(glm::greaterThan(visible.min_m, visible.max_m));
  return empty ? receivers : visible;
}

bool needs_cube_map(const scene::LightPose& light, const scene::Aabb& casters) {
  if (light.type != scene::LightType::Point) return false;
  const float distance_m = glm::length(casters.centre() - light.position_m);
  const float radius_m = casters.radius_m();
  return distance_m <= radius_m ||
         std::asin(radius_m / distance_m) > glm::radians(kWidestSingleMapHalfAngleDeg);
}

CubeFrustum fit_cube_frustum(const scene::LightPose& light, const scene::Aabb& casters,
                             const scene::Aabb& receivers, int map_size_texels) {
  // GL's cube-map face order and orientation: each face looks down its axis with these ups.
  static const glm::vec3 kAxes[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                     {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  static const glm::vec3 kUps[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1},
                                    {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
  CubeFrustum cube;
  float farthest_m = 1e-3f;
  for (const scene::Aabb* box : {&casters, &receivers}) {
    for (int corner = 0; corner < 8; ++corner) {
      glm::vec3 p((corner & 1) ? box->max_m.x : box->min_m.x,
                  (corner & 2) ? box->max_m.y : box->min_m.y,
                  (corner & 4) ? box->max_m.z : box->min_m.z);
      farthest_m = std::max(farthest_m, glm::length(p - light.position_m));
    }
  }
  cube.far_m = farthest_m * 1.01f;
  // Short of the nearest caster: its box's distance when outside it, else a thousandth of the
  // range (24-bit depth then still resolves ~far / 16,000 at the far end).
  const glm::vec3 nearest_point = glm::clamp(light.position_m, casters.min_m, casters.max_m);
  const float box_distance_m = glm::length(nearest_point - light.position_m);
  cube.near_m = std::max(0.9f * box_distance_m, cube.far_m * 1e-3f);
  const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, cube.near_m, cube.far_m);
  for (int face = 0; face < 6; ++face) {
    cube.face_view_projection[size_t(face)] =
        projection * glm::lookAt(light.position_m, light.position_m + kAxes[face], kUps[face]);
  }
  cube.texel_m_at_unit_distance = 2.0f / float(map_size_texels);
  return cube;
}

}  // namespace hatchlight::shadows
