#include "scene/mesh_simplify.h"

namespace hatchlight::scene {

bool mesh_simplification_available() { return false; }

SimplifiedMesh simplify_mesh(const Mesh& mesh, std::uint64_t, double) { return {mesh, 0.0}; }

SimplifiedMesh simplify_caster(const Mesh& mesh, std::uint64_t, double) { return {mesh, 0.0}; }

void optimize_vertex_order(Mesh&) {}

}  // namespace hatchlight::scene
