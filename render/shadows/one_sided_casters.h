#pragma once
// Which casters' light depth may be drawn from their light-facing triangles alone. Pure CPU.
//
// The light depth pass is rasterisation-bound on llvmpipe: the default exhibit's 8k-triangle
// knot costs 0.5 ms of vertex work and setup and 6.8 ms (CPU, both threads) of rasterising
// into a 768-texel map. A closed mesh wound outwards, seen from a light outside it, is first
// met by the light through a triangle facing the light, so the map's nearest depth is the
// same without the triangles facing away: culling them halves the pass. Open meshes,
// billboards, inside-out meshes and a light inside a caster's bounds keep both sides.
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "shadows/edge_adjacency.h"
#include "shadows/light_frustum_fit.h"
#include "shadows/shadow_volume_casters.h"

namespace hatchlight::shadows {

struct OneSidedCaster {
  bool closed_outward = false;  // the mesh the depth pass draws: closed, counter-clockwise
                                // seen from outside in the world (positive signed volume,
                                // a placement that does not mirror)
  glm::vec3 centre_m{0.0f};     // its world bounding sphere
  float radius_m = 0.0f;
};

// Closed (every edge's orientations cancel) and enclosing a positive signed volume.
bool closed_and_wound_outward(const EdgeAdjacency& adjacency);

// One per object of `scene` (by index; non-casters stay two-sided), for the mesh the depth
// pass draws (an imported model's coarser caster mesh where it has one), from the adjacency
// `casters` (volume_casters(scene)) already holds.
std::vector<OneSidedCaster> one_sided_casters(const scene::Scene& scene,
                                              const std::vector<VolumeCaster>& casters);

// The same made from `scene` alone, for a renderer given no ScenePreparation (the render and
// bench commands): welds and walks the edges of each caster's depth mesh only.
std::vector<OneSidedCaster> one_sided_casters(const scene::Scene& scene);

// Whether `caster`'s faces turned away from the light may be culled in a depth pass through
// `frustum`: an orthographic (directional) frustum's eye is behind every caster; a
// perspective one's (the light, or an area light's sample) must be outside its bounding
// sphere.
bool may_cull_back_faces(const OneSidedCaster& caster, const LightFrustum& frustum);

}  // namespace hatchlight::shadows
