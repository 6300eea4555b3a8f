#include "shadows/near_clip_volume.h"

namespace hatchlight::shadows {
namespace {

// A plane through `point` with normal `normal` turned so that `inside` is on its positive
// side; none when the normal is degenerate (then it rejects nothing: conservative).
void add_plane(std::vector<glm::vec4>& planes, glm::vec3 normal, const glm::vec3& point,
               const glm::vec3& inside) {
  const float length = glm::length(normal);
  if (!(length > 1e-12f)) return;
  normal /= length;
  float offset = -glm::dot(normal, point);
  if (glm::dot(normal, inside) + offset < 0.0f) {
    normal = -normal;
    offset = -offset;
  }
  planes.emplace_back(normal, offset);
}

}  // namespace

NearClipVolume::NearClipVolume(const glm::mat4& inverse_view_projection, const glm::vec4& light) {
  std::array<glm::vec3, 4> corners;
  const glm::vec2 ndc[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};  // around the rectangle
  glm::vec3 centre(0.0f);
  for (int i = 0; i < 4; ++i) {
    glm::vec4 world = inverse_view_projection * glm::vec4(ndc[i], -1.0f, 1.0f);
    corners[size_t(i)] = glm::vec3(world) / world.w;
    centre += 0.25f * corners[size_t(i)];
  }
  const bool directional = light.w == 0.0f;
  const glm::vec3 towards_light = directional ? glm::vec3(light) : glm::vec3(light) - centre;
  // A point strictly inside the hull: between the rectangle's centre and the light.
  const glm::vec3 inside =
      centre + 0.5f * (directional ? glm::normalize(towards_light) : towards_light);
  const glm::vec3 rectangle_normal = glm::cross(corners[1] - corners[0], corners[3] - corners[0]);
  add_plane(planes_, rectangle_normal, centre, inside);
  for (int i = 0; i < 4; ++i) {
    const glm::vec3& a = corners[size_t(i)];
    const glm::vec3& b = corners[size_t((i + 1) % 4)];
    const glm::vec3 along = directional ? towards_light : glm::vec3(light) - a;
    add_plane(planes_, glm::cross(b - a, along), a, inside);
  }
}

bool NearClipVolume::may_intersect(const glm::vec3& centre_m, float radius_m) const {
  for (const glm::vec4& plane : planes_) {
    if (glm::dot(glm::vec3(plane), centre_m) + plane.w < -radius_m) return false;
  }
  return true;
}

}  // namespace hatchlight::shadows
