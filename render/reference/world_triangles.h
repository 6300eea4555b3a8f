#pragma once
// The scene's triangles in world space, exactly as the renderer transforms them
// (model · position in float), for the ray caster and for export.
#include <cstdint>
#include <functional>
#include <vector>

#include "reference/ray.h"
#include "scene/scene.h"

namespace hatchlight::reference {

// One object's vertices in world space, in mesh order (Mesh::indices index them).
std::vector<glm::vec3> world_positions(const scene::SceneObject& object);

struct WorldTriangles {
  std::vector<Triangle> triangles;
  std::vector<uint32_t> object_index;  // per triangle: index into Scene::objects
};

using ObjectFilter = std::function<bool(const scene::SceneObject&)>;

// Every triangle of the objects that `keep` accepts, object by object in scene order.
WorldTriangles collect_world_triangles(const scene::Scene& scene, const ObjectFilter& keep);

bool casts_or_receives(const scene::SceneObject& object);

}  // namespace hatchlight::reference
