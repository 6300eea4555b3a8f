#include "shadows/one_sided_casters.h"

namespace hatchlight::shadows {
namespace {

// As volume_casters()'s welding: seam duplicates differ by float rounding, real vertices by
// far more (a fraction of the mesh's bounding-box diagonal).
constexpr float kOneSidedWeldToleranceFraction = 1e-5f;

bool mesh_closed_and_wound_outward(const scene::Mesh& mesh) {
  const float diagonal_m = glm::distance(mesh.bounds_min(), mesh.bounds_max());
  return closed_and_wound_outward(
      EdgeAdjacency(mesh.positions(), mesh.indices, kOneSidedWeldToleranceFraction * diagonal_m));
}

}  // namespace

bool closed_and_wound_outward(const EdgeAdjacency& adjacency) {
  if (!adjacency.closed() || adjacency.triangles().empty()) return false;
  // Each shell (triangles joined through their corners; closed, as every edge cancels) on its
  // own: one wound inwards inside a positive total would write its far side into the map.
  const std::vector<glm::vec3>& p = adjacency.welded_positions();
  std::vector<uint32_t> shell(p.size());
  for (uint32_t v = 0; v < shell.size(); ++v) shell[v] = v;
  const auto root = [&](uint32_t v) {
    while (shell[v] != v) v = shell[v] = shell[shell[v]];
    return v;
  };
  for (const glm::uvec3& t : adjacency.triangles()) {
    shell[root(t.y)] = root(t.x);
    shell[root(t.z)] = root(t.x);
  }
  // Six times each shell's signed volume: positive when its triangles wind counter-clockwise
  // seen from outside (GL's front faces). Summed in double: a large shell's terms cancel.
  std::vector<double> six_volume(p.size(), 0.0);
  for (const glm::uvec3& t : adjacency.triangles()) {
    const glm::dvec3 a(p[t.x]), b(p[t.y]), c(p[t.z]);
    six_volume[root(t.x)] += glm::dot(a, glm::cross(b, c));
  }
  for (const glm::uvec3& t : adjacency.triangles()) {
    if (!(six_volume[root(t.x)] > 0.0)) return false;
  }
  return true;
}

std::vector<OneSidedCaster> one_sided_casters(const std::vector<VolumeCaster>& casters,
                                              size_t object_count) {
  std::vector<OneSidedCaster> by_object(object_count);
  for (const VolumeCaster& caster : casters) {
    if (caster.object_index < 0 || size_t(caster.object_index) >= object_count) continue;
    const VolumeMesh& depth_mesh = caster.coarse ? *caster.coarse : caster.drawn;
    // A mirroring placement turns the winding inside out.
    const bool outward =
        closed_and_wound_outward(depth_mesh.adjacency) && glm::determinant(caster.model) > 0.0f;
    by_object[size_t(caster.object_index)] = {outward, caster.centre_m, caster.radius_m};
  }
  return by_object;
}

std::vector<OneSidedCaster> one_sided_casters(const scene::Scene& scene) {
  std::vector<OneSidedCaster> by_object(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& object = scene.objects[i];
    if (!object.casts_shadow) continue;
    const scene::Mesh& depth_mesh = object.caster_mesh ? *object.caster_mesh : object.mesh;
    // The drawn mesh's bounds: a simplified caster mesh may stand a little outside the model's.
    const scene::Aabb world =
        scene::transform_bounds({depth_mesh.bounds_min(), depth_mesh.bounds_max()}, object.model);
    by_object[i] = {
        mesh_closed_and_wound_outward(depth_mesh) && glm::determinant(object.model) > 0.0f,
        world.centre(), world.radius_m()};
  }
  return by_object;
}

bool may_cull_back_faces(const OneSidedCaster& caster, const LightFrustum& frustum) {
  if (!caster.closed_outward) return false;
  if (!frustum.perspective) return true;
  const glm::vec3 eye_m(glm::inverse(frustum.view)[3]);
  return glm::distance(eye_m, caster.centre_m) > caster.radius_m;
}

}  // namespace hatchlight::shadows
