#pragma once
// Fewer triangles for an imported model, and its triangles in the order the GPU's caches like:
// the one interface to meshoptimizer (in mesh_simplify_meshopt.cpp only). Without it
// (mesh_simplify_none.cpp) meshes are kept as they are.
#include <cstdint>

#include "scene/mesh.h"

namespace hatchlight::scene {

bool mesh_simplification_available();

struct SimplifiedMesh {
  Mesh mesh;
  // The simplifier's estimate of its deviation (the mesh's units), scaled to what it measured at
  // most; <= the bound asked for.
  double error = 0.0;
  // Simplified over welded positions: normals and hatch_uv are 0, for the caller to make again
  // (model_detail.h), since the seams that split them moved.
  bool positions_only = false;
};

// Collapses edges until `target_triangles` or until the surface would leave `max_error` (the
// mesh's units) of the input's, whichever comes first. Positions are welded first, so seams
// that split vertices (crease normals, hatch charts) simplify like the rest of the surface; open
// borders are locked, so a scan's holes stay where they are. A mesh already within the target
// comes back as it is; otherwise positions only (`positions_only`), unused vertices dropped.
SimplifiedMesh simplify_mesh(const Mesh& mesh, std::uint64_t target_triangles, double max_error);

// A shadow caster: positions only, welded (so a crease's split vertices do not open it and it
// simplifies across them), simplified as above; normals area-weighted from its faces. It is
// not pulled inwards: an inset measured worse (a lit band along the terminator) than the
// deviation itself (tests/render/model_detail_render_test.cpp).
SimplifiedMesh simplify_caster(const Mesh& mesh, std::uint64_t target_triangles, double max_error);

// Vertex cache, then overdraw (within 5% of the cache's best), then vertex fetch order.
void optimize_vertex_order(Mesh& mesh);

}  // namespace hatchlight::scene
