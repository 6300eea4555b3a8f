#include <meshoptimizer.h>

#include <cstddef>

#include "scene/mesh_simplify.h"

namespace hatchlight::scene {
namespace {

constexpr float kOverdrawThreshold = 1.05f;  // vertex cache misses allowed for less overdraw
// meshoptimizer's error is a quadric estimate, not a bound: the largest distance of the
// original's vertices from the result measured up to 1.5 times it (a dense sphere, spot.obj;
// tests/unit/scene/model_detail_test.cpp), so it is given half the bound asked for.
constexpr double kSimplifierErrorShare = 0.5;

const float* positions_of(const Mesh& mesh) { return &mesh.vertices[0].position_m.x; }

// Keeps the vertices the indices use, in first-use order.
void compact_vertices(Mesh& mesh) {
  if (mesh.indices.empty()) {
    mesh.vertices.clear();
    return;
  }
  std::vector<Vertex> used(mesh.vertices.size());
  const size_t count =
      meshopt_optimizeVertexFetch(used.data(), mesh.indices.data(), mesh.indices.size(),
                                  mesh.vertices.data(), mesh.vertices.size(), sizeof(Vertex));
  used.resize(count);
  mesh.vertices = std::move(used);
}

SimplifiedMesh simplified(const Mesh& mesh, std::uint64_t target_triangles, double max_error) {
  SimplifiedMesh out;
  out.mesh.vertices = mesh.vertices;
  if (mesh.indices.size() / 3 <= target_triangles || mesh.vertices.empty()) {
    out.mesh.indices = mesh.indices;
    return out;
  }
  const float scale =
      meshopt_simplifyScale(positions_of(mesh), mesh.vertices.size(), sizeof(Vertex));
  const float relative_error =
      scale > 0.0f ? float(kSimplifierErrorShare * max_error / scale) : 0.0f;
  out.mesh.indices.resize(mesh.indices.size());
  float result_error = 0.0f;
  const size_t count = meshopt_simplify(
      out.mesh.indices.data(), mesh.indices.data(), mesh.indices.size(), positions_of(mesh),
      mesh.vertices.size(), sizeof(Vertex), size_t(target_triangles) * 3, relative_error,
      meshopt_SimplifyLockBorder, &result_error);
  out.mesh.indices.resize(count);
  out.error = double(result_error) * scale / kSimplifierErrorShare;
  compact_vertices(out.mesh);
  return out;
}

}  // namespace

bool mesh_simplification_available() { return true; }

SimplifiedMesh simplify_mesh(const Mesh& mesh, std::uint64_t target_triangles, double max_error) {
  return simplified(mesh, target_triangles, max_error);
}

SimplifiedMesh simplify_caster(const Mesh& mesh, std::uint64_t target_triangles, double max_error) {
  // Welded by position alone: a crease's split vertices become one, so the caster is closed
  // where the model is and simplifies across its seams.
  Mesh welded;
  if (!mesh.vertices.empty()) {
    std::vector<Vertex> positions(mesh.vertices.size());
    for (size_t i = 0; i < positions.size(); ++i) {
      // + 0: -0 and 0 are one position (the weld compares bytes).
      positions[i] = {mesh.vertices[i].position_m + glm::vec3(0.0f), glm::vec3(0.0f),
                      glm::vec2(0.0f)};
    }
    std::vector<unsigned int> remap(positions.size());
    const size_t unique =
        meshopt_generateVertexRemap(remap.data(), mesh.indices.data(), mesh.indices.size(),
                                    positions.data(), positions.size(), sizeof(Vertex));
    welded.vertices.resize(unique);
    welded.indices.resize(mesh.indices.size());
    meshopt_remapVertexBuffer(welded.vertices.data(), positions.data(), positions.size(),
                              sizeof(Vertex), remap.data());
    meshopt_remapIndexBuffer(welded.indices.data(), mesh.indices.data(), mesh.indices.size(),
                             remap.data());
  }
  SimplifiedMesh out = simplified(welded, target_triangles, max_error);
  std::vector<Vertex>& vertices = out.mesh.vertices;
  const std::vector<uint32_t>& indices = out.mesh.indices;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const glm::vec3& a = vertices[indices[t]].position_m;
    const glm::vec3 face = glm::cross(vertices[indices[t + 1]].position_m - a,
                                      vertices[indices[t + 2]].position_m - a);
    for (size_t k = 0; k < 3; ++k) vertices[indices[t + k]].normal += face;  // area-weighted
  }
  for (Vertex& vertex : vertices) {
    const float length = glm::length(vertex.normal);
    vertex.normal = length > 0.0f ? vertex.normal / length : glm::vec3(0.0f);
  }
  return out;
}

void optimize_vertex_order(Mesh& mesh) {
  if (mesh.indices.empty()) return;
  std::vector<uint32_t> reordered(mesh.indices.size());
  meshopt_optimizeVertexCache(reordered.data(), mesh.indices.data(), mesh.indices.size(),
                              mesh.vertices.size());
  meshopt_optimizeOverdraw(mesh.indices.data(), reordered.data(), reordered.size(),
                           positions_of(mesh), mesh.vertices.size(), sizeof(Vertex),
                           kOverdrawThreshold);
  compact_vertices(mesh);
}

}  // namespace hatchlight::scene
