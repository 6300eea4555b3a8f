#include "shadows/planar_receivers.h"

#include <algorithm>
#include <cmath>

namespace hatchlight::shadows {

std::optional<glm::vec4> mesh_plane(const scene::Mesh& mesh, const glm::mat4& model,
                                    float tolerance_fraction) {
  if (mesh.vertices.empty()) return std::nullopt;
  auto world = [&](uint32_t i) {
    return glm::vec3(model * glm::vec4(mesh.vertices[i].position_m, 1.0f));
  };
  // The area-weighted normal of the triangles: their facing, and the plane's direction for
  // a flat mesh (a sum over all triangles, so slivers do not decide it).
  glm::vec3 normal(0.0f);
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 a = world(mesh.indices[t]), b = world(mesh.indices[t + 1]),
                    c = world(mesh.indices[t + 2]);
    normal += glm::cross(b - a, c - a);
  }
  const float length = glm::length(normal);
  if (!(length > 0.0f)) return std::nullopt;
  normal /= length;
  scene::Aabb box = scene::Aabb::empty();
  glm::vec3 centroid(0.0f);  // on the plane of a flat mesh (a box centre need not be)
  for (uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    box.expand(world(i));
    centroid += world(i) / float(mesh.vertices.size());
  }
  const float tolerance_m = tolerance_fraction * glm::distance(box.min_m, box.max_m);
  const float offset = -glm::dot(normal, centroid);
  for (uint32_t i = 0; i < mesh.vertices.size(); ++i) {
    if (std::abs(glm::dot(normal, world(i)) + offset) > tolerance_m) return std::nullopt;
  }
  return glm::vec4(normal, offset);
}

glm::mat4 planar_projection(const glm::vec4& plane, const glm::vec4& light) {
  const float plane_dot_light = glm::dot(plane, light);
  // Column-major: element [column][row] = (P·L) δ - L[row] P[column].
  glm::mat4 m(0.0f);
  for (int column = 0; column < 4; ++column) {
    for (int row = 0; row < 4; ++row) {
      m[column][row] = (row == column ? plane_dot_light : 0.0f) - light[row] * plane[column];
    }
  }
  return m;
}

}  // namespace hatchlight::shadows
