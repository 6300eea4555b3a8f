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
  // Six times the signed volume: positive when the triangles wind counter-clockwise seen
  // from outside (GL's front faces). Summed in double: a large mesh's terms cancel.
  const std::vector<glm::vec3>& p = adjacency.welded_positions();
  double six_volume = 0.0;
  for (const glm::uvec3& t : adjacency.triangles()) {
    const glm::dvec3 a(p[t.x]), b(p[t.y]), c(p[t.z]);
    six_volume += glm::dot(a, glm::cross(b, c));
  }
  return six_volume > 0.0;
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
    const scene::Aabb world =
        scene::transform_bounds({object.mesh.bounds_min(), object.mesh.bounds_max()}, object.model);
    const scene::Mesh& depth_mesh = object.caster_mesh ? *object.caster_mesh : object.mesh;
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
