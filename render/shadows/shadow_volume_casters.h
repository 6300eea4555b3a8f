#pragma once
// What the volume technique keeps of each shadow caster, made once per scene from its meshes.
// CPU only (no GL): the edge adjacency of a 2^20-triangle mesh takes seconds, so a scene load
// makes it on its worker thread (scene_preparation.h) and the frame loop never waits for it.
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shadows/edge_adjacency.h"

namespace hatchlight::shadows {

// `mesh`'s edge adjacency, its seam duplicates welded (`positions`: mesh.positions()).
EdgeAdjacency welded_adjacency(const scene::Mesh& mesh, const std::vector<glm::vec3>& positions);

// A mesh's positions (unwelded: its triangles are the volume's caps) and welded adjacency.
struct VolumeMesh {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  EdgeAdjacency adjacency;
};

struct VolumeCaster {
  int object_index = 0;  // in the scene
  glm::mat4 model{1.0f};
  VolumeMesh drawn;
  // An imported model's coarser caster mesh (scene/model_detail.h), for z-pass only: z-pass
  // counts silhouettes, which it moves by at most its error. z-fail's near cap is the caster's
  // own lit side, and where the drawn surface dips inside a coarser one it shadows itself
  // (2.7 % of a scan's pixels off the reference against 0.03 % from the drawn mesh); a 1.6 M
  // scan's volumes from its 67 k drawn triangles cost 3.5x the default exhibit's frame, from its
  // 17 k-triangle caster 1.3x.
  std::optional<VolumeMesh> coarse;
  glm::vec3 centre_m{0.0f};  // world-space bounding sphere, for the z-pass/z-fail choice
  float radius_m = 0.0f;

  const VolumeMesh& counted_by(bool zfail) const { return zfail || !coarse ? drawn : *coarse; }
};

// One per object that casts a shadow, in the scene's order.
std::vector<VolumeCaster> volume_casters(const scene::Scene& scene);

}  // namespace hatchlight::shadows
