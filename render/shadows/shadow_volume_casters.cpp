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
    // The drawn mesh, never a model's coarser caster mesh (scene/model_detail.h): z-fail's near
    // cap is the caster's own lit side, and where the drawn surface dipped inside a coarser cap
    // it shadowed itself (1.4 % of a scan's pixels off the reference against 0.1 % this way).
    const scene::Mesh& mesh = object.mesh;
    std::vector<glm::vec3> positions;
    positions.reserve(mesh.vertices.size());
    for (const scene::Vertex& v : mesh.vertices) positions.push_back(v.position_m);
    const float diagonal_m = glm::distance(mesh.bounds_min(), mesh.bounds_max());
    EdgeAdjacency adjacency(positions, mesh.indices, kWeldToleranceFraction * diagonal_m);
    const scene::Aabb world =
        scene::transform_bounds({mesh.bounds_min(), mesh.bounds_max()}, object.model);
    casters.push_back(VolumeCaster{int(i), object.model, std::move(positions), mesh.indices,
                                   std::move(adjacency), world.centre(), world.radius_m()});
  }
  return casters;
}

}  // namespace hatchlight::shadows
