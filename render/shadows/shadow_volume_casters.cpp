#include "shadows/shadow_volume_casters.h"

namespace hatchlight::shadows {
namespace {

// Welding tolerance as a fraction of a mesh's bounding-box diagonal: seam duplicates differ
// by float rounding of sin/cos (about 1e-7 relative), real vertices by far more.
constexpr float kWeldToleranceFraction = 1e-5f;

}  // namespace

std::vector<VolumeCaster> volume_casters(const scene::Scene& scene) {
  std::vector<VolumeCaster> casters;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& object = scene.objects[i];
    if (!object.casts_shadow) continue;
    std::vector<glm::vec3> positions;
    positions.reserve(object.mesh.vertices.size());
    for (const scene::Vertex& v : object.mesh.vertices) positions.push_back(v.position_m);
    const float diagonal_m = glm::distance(object.mesh.bounds_min(), object.mesh.bounds_max());
    EdgeAdjacency adjacency(positions, object.mesh.indices, kWeldToleranceFraction * diagonal_m);
    const scene::Aabb world =
        scene::transform_bounds({object.mesh.bounds_min(), object.mesh.bounds_max()}, object.model);
    casters.push_back(VolumeCaster{int(i), object.model, std::move(positions), std::move(adjacency),
                                   world.centre(), world.radius_m()});
  }
  return casters;
}

}  // namespace hatchlight::shadows
