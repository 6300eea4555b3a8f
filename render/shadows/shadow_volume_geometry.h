#pragma once
// The triangles of one caster's shadow volume for one light, from its edge adjacency.
// Pure CPU (glm only). Vertices are homogeneous, in the caster's model space: w = 1 on the
// mesh, w = 0 for points extruded to infinity away from the light, so the volume is
// unbounded and needs a projection with an infinite far plane to stay unclipped.
//
// Every triangle winds counter-clockwise seen from outside the volume, so a two-sided
// stencil pass counts entries (front faces) and exits (back faces).
#include <vector>

#include <glm/glm.hpp>

#include "shadows/edge_adjacency.h"

namespace hatchlight::shadows {

struct CasterMesh {
  const EdgeAdjacency* adjacency = nullptr;
  // The caster's own (unwelded) vertex positions and triangles: caps are drawn from these,
  // so a near cap rasterises to exactly the depths the caster itself has.
  const std::vector<glm::vec3>* positions = nullptr;
  const std::vector<uint32_t>* indices = nullptr;
};

// Appends the volume of `caster` for `light` ((position, 1) point or (direction towards the
// light, 0) directional, in model space): side quads on the silhouette (repeated by
// multiplicity) and, with `caps`, the light-facing triangles (near cap) and the same
// projected to infinity (far cap; none for a directional light, whose far cap is one point).
// `weights` and `silhouette` are scratch space the caller keeps between frames.
void append_shadow_volume(const CasterMesh& caster, const glm::vec4& light, bool caps,
                          std::vector<int8_t>& weights, std::vector<SilhouetteEdge>& silhouette,
                          std::vector<glm::vec4>& out);

}  // namespace hatchlight::shadows
