#include "scene/mesh.h"

#include <limits>

namespace hatchlight::scene {

Aabb Aabb::empty() {
  constexpr float inf = std::numeric_limits<float>::infinity();
  return Aabb{glm::vec3(inf), glm::vec3(-inf)};
}

void Aabb::expand(const glm::vec3& point) {
  min_m = glm::min(min_m, point);
  max_m = glm::max(max_m, point);
}

glm::vec3 Mesh::bounds_min() const {
  glm::vec3 low(std::numeric_limits<float>::infinity());
  for (const Vertex& v : vertices) low = glm::min(low, v.position_m);
  return low;
}

std::vector<glm::vec3> Mesh::positions() const {
  std::vector<glm::vec3> out;
  out.reserve(vertices.size());
  for (const Vertex& v : vertices) out.push_back(v.position_m);
  return out;
}

glm::vec3 Mesh::bounds_max() const {
  glm::vec3 high(-std::numeric_limits<float>::infinity());
  for (const Vertex& v : vertices) high = glm::max(high, v.position_m);
  return high;
}

MeshSize size_of(const Mesh& mesh) { return {mesh.vertices.size(), mesh.indices.size() / 3}; }

Aabb transform_bounds(const Aabb& box, const glm::mat4& transform) {
  Aabb out = Aabb::empty();
  for (int corner = 0; corner < 8; ++corner) {
    glm::vec3 p((corner & 1) ? box.max_m.x : box.min_m.x, (corner & 2) ? box.max_m.y : box.min_m.y,
                (corner & 4) ? box.max_m.z : box.min_m.z);
    out.expand(glm::vec3(transform * glm::vec4(p, 1.0f)));
  }
  return out;
}

}  // namespace hatchlight::scene
