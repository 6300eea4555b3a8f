#include "reference/light_visibility.h"

#include <cmath>
#include <utility>
#include <vector>

#include "reference/area_sampling.h"

namespace hatchlight::reference {
namespace {

// Towards the light's centre from `point_m` (not normalised).
glm::vec3 towards_light(const glm::vec3& point_m, const ReferenceLight& light) {
  return light.pose.type == scene::LightType::Directional ? -light.pose.direction
                                                          : light.pose.position_m - point_m;
}

}  // namespace

LightVisibility::LightVisibility(std::span<const Triangle> casters, float ray_offset_m,
                                 SpriteCutOuts cut_outs)
    : casters_(casters), ray_offset_m_(ray_offset_m), cut_outs_(std::move(cut_outs)) {}

bool LightVisibility::blocked(const glm::vec3& origin_m, const glm::vec3& sample_offset_m,
                              const ReferenceLight& light) const {
  Ray ray;
  ray.origin = origin_m;
  ray.t_min = 0.0f;
  if (light.pose.type == scene::LightType::Directional) {
    // The light is at infinity: the ray never ends.
    ray.direction = -light.pose.direction * light.distance_m + sample_offset_m;
  } else {
    // Ends at the light sample: t = 1.
    ray.direction = light.pose.position_m + sample_offset_m - origin_m;
    ray.t_max = 1.0f;
  }
  if (cut_outs_.empty()) return casters_.any_hit(ray);
  return casters_.any_hit(ray, [this](uint32_t triangle, const glm::vec3& barycentric) {
    return cut_outs_.opaque(triangle, barycentric);
  });
}

float LightVisibility::visibility(const glm::vec3& point_m, const glm::vec3& geometric_normal,
                                  const ReferenceLight& light, const LightSampling& sampling,
                                  uint64_t seed) const {
  const glm::vec3 to_light = towards_light(point_m, light);
  const float side = glm::dot(geometric_normal, to_light) < 0.0f ? -1.0f : 1.0f;
  const glm::vec3 origin_m = point_m + side * ray_offset_m_ * geometric_normal;
  // A zero-radius light is the point itself: one ray is exact.
  if (sampling.mode == LightMode::Hard || light.radius_m <= 0.0f) {
    return blocked(origin_m, glm::vec3(0.0f), light) ? 0.0f : 1.0f;
  }
  glm::vec3 tangent, bitangent;
  scene::perpendicular_basis(glm::normalize(light.pose.direction), tangent, bitangent);
  const std::vector<glm::vec2> samples = stratified_area_samples(
      light.pose.area_shape, light.pose.area_aspect, sampling.strata_per_axis, seed);
  int unblocked = 0;
  for (const glm::vec2& sample : samples) {
    const glm::vec3 offset_m = light.radius_m * (sample.x * tangent + sample.y * bitangent);
    if (!blocked(origin_m, offset_m, light)) ++unblocked;
  }
  return float(unblocked) / float(samples.size());
}

}  // namespace hatchlight::reference
