#include "reference/world_triangles.h"

namespace hatchlight::reference {

std::vector<glm::vec3> world_positions(const scene::SceneObject& object) {
  std::vector<glm::vec3> positions;
  positions.reserve(object.mesh.vertices.size());
  for (const scene::Vertex& vertex : object.mesh.vertices) {
    positions.emplace_back(object.model * glm::vec4(vertex.position_m, 1.0f));
  }
  return positions;
}

WorldTriangles collect_world_triangles(const scene::Scene& scene, const ObjectFilter& keep) {
  WorldTriangles out;
  for (uint32_t object_index = 0; object_index < scene.objects.size(); ++object_index) {
    const scene::SceneObject& object = scene.objects[object_index];
    if (!keep(object)) continue;
    const std::vector<glm::vec3> positions = world_positions(object);
    const std::vector<uint32_t>& indices = object.mesh.indices;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
      out.triangles.push_back(
          {positions[indices[i]], positions[indices[i + 1]], positions[indices[i + 2]]});
      out.object_index.push_back(object_index);
    }
  }
  return out;
}

bool casts_or_receives(const scene::SceneObject& object) {
  return object.casts_shadow || object.receives_shadow;
}

}  // namespace hatchlight::reference
