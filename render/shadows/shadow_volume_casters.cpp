#include "shadows/shadow_volume_casters.h"

namespace hatchlight::shadows {
namespace {

// Welding tolerance as a fraction of a mesh's bounding-box diagonal: seam duplicates differ
// by float rounding of sin/cos (about 1e-7 relative), real vertices by far more.
constexpr float kWeldToleranceFraction = 1e-5f;

VolumeMesh volume_mesh(const scene::Mesh& mesh) {
  std::vector<glm::vec3> positions = mesh.positions();
  EdgeAdjacency adjacency = welded_adjacency(mesh, positions);
  return VolumeMesh{std::move(positions), mesh.indices, std::move(adjacency)};
}

}  // namespace

EdgeAdjacency welded_adjacency(const scene::Mesh& mesh, const std::vector<glm::vec3>& positions) {
  const float diagonal_m = glm::distance(mesh.bounds_min(), mesh.bounds_max());
  return EdgeAdjacency(positions, mesh.indices, kWeldToleranceFraction * diagonal_m);
}

std::vector<VolumeCaster> volume_casters(const scene::Scene& scene) {
  std::vector<VolumeCaster> casters;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& object = scene.objects[i];
    if (!object.casts_shadow) continue;
    const scene::Aabb world =
        scene::transform_bounds({object.mesh.bounds_min(), object.mesh.bounds_max()}, object.model);
    std::optional<VolumeMesh> coarse;
    if (object.caster_mesh) coarse = volume_mesh(*object.caster_mesh);
    casters.push_back(VolumeCaster{int(i), object.model, volume_mesh(object.mesh),
                                   std::move(coarse), world.centre(), world.radius_m()});
  }
  return casters;
}

}  // namespace hatchlight::shadows
