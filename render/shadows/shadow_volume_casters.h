#pragma once
// What the volume technique keeps of each shadow caster, made once per scene from its meshes.
// CPU only (no GL): the edge adjacency of a 2^20-triangle mesh takes seconds, so a scene load
// makes it on its worker thread (scene_preparation.h) and the frame loop never waits for it.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shadows/edge_adjacency.h"

namespace hatchlight::shadows {

struct VolumeCaster {
  int object_index = 0;  // in the scene
  glm::mat4 model{1.0f};
  // The drawn mesh's (never a model's coarser caster mesh: see volume_casters), unwelded; its
  // triangles are the volume's caps.
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  EdgeAdjacency adjacency;
  glm::vec3 centre_m{0.0f};  // world-space bounding sphere, for the z-pass/z-fail choice
  float radius_m = 0.0f;
};

// One per object that casts a shadow, in the scene's order.
std::vector<VolumeCaster> volume_casters(const scene::Scene& scene);

}  // namespace hatchlight::shadows
