#include "shadows/one_sided_casters.h"

namespace hatchlight::shadows {
namespace {

// `object`'s entry, from the adjacency of the mesh its light depth is drawn from.
OneSidedCaster one_sided_caster(const scene::SceneObject& object,
                                const EdgeAdjacency& depth_adjacency) {
  const scene::Mesh& depth_mesh = object.caster_mesh ? *object.caster_mesh : object.mesh;
  const scene::Aabb world =
      scene::transform_bounds({depth_mesh.bounds_min(), depth_mesh.bounds_max()}, object.model);
  // A mirroring placement turns the winding inside out.
  return {closed_and_wound_outward(depth_adjacency) && glm::determinant(object.model) > 0.0f,
          world.centre(), world.radius_m()};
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

std::vector<OneSidedCaster> one_sided_casters(const scene::Scene& scene,
                                              const std::vector<VolumeCaster>& casters) {
  std::vector<OneSidedCaster> by_object(scene.objects.size());
  for (const VolumeCaster& caster : casters) {
    const VolumeMesh& depth_mesh = caster.coarse ? *caster.coarse : caster.drawn;
    by_object[size_t(caster.object_index)] =
        one_sided_caster(scene.objects[size_t(caster.object_index)], depth_mesh.adjacency);
  }
  return by_object;
}

std::vector<OneSidedCaster> one_sided_casters(const scene::Scene& scene) {
  std::vector<OneSidedCaster> by_object(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& object = scene.objects[i];
    if (!object.casts_shadow) continue;
    const scene::Mesh& depth_mesh = object.caster_mesh ? *object.caster_mesh : object.mesh;
    by_object[i] = one_sided_caster(object, welded_adjacency(depth_mesh, depth_mesh.positions()));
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
