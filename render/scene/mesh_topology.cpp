#include "scene/mesh_topology.h"

#include <algorithm>
#include <numeric>

namespace hatchlight::scene {
namespace {

// Union-find over vertices, for the boundary loops.
class VertexSets {
 public:
  explicit VertexSets(std::uint32_t count) : parent_(count) {
    std::iota(parent_.begin(), parent_.end(), 0u);
  }
  std::uint32_t find(std::uint32_t v) {
    while (parent_[v] != v) v = parent_[v] = parent_[parent_[v]];
    return v;
  }
  void join(std::uint32_t a, std::uint32_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::uint32_t> parent_;
};

}  // namespace

TriangleEdges triangle_edges(const std::vector<std::uint32_t>& indices) {
  struct Corner {
    std::uint64_t key;
    TriangleEdges::Use use;
  };
  std::vector<Corner> corners;
  corners.reserve(indices.size());
  for (std::size_t t = 0; t * 3 < indices.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = indices[3 * t + k], b = indices[3 * t + (k + 1) % 3];
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      corners.push_back({key, {std::uint32_t(t), a < b}});
    }
  }
  std::sort(corners.begin(), corners.end(), [](const Corner& x, const Corner& y) {
    return x.key != y.key ? x.key < y.key : x.use.triangle < y.use.triangle;
  });
  TriangleEdges edges;
  edges.uses.reserve(corners.size());
  for (const Corner& corner : corners) {
    if (edges.keys.empty() || edges.keys.back() != corner.key) {
      edges.keys.push_back(corner.key);
      edges.offsets.push_back(std::uint32_t(edges.uses.size()));
    }
    edges.uses.push_back(corner.use);
  }
  edges.offsets.push_back(std::uint32_t(edges.uses.size()));
  return edges;
}

MeshTopology measure_topology(const TriangleEdges& edges, std::uint32_t vertex_count,
                              std::uint64_t components, std::uint64_t non_orientable_components) {
  MeshTopology topology;
  topology.known = true;
  topology.components = components;
  topology.non_orientable_components = non_orientable_components;
  VertexSets loops(vertex_count);
  std::vector<bool> on_boundary(vertex_count, false);
  for (std::size_t e = 0; e < edges.count(); ++e) {
    const std::uint32_t uses = edges.use_count(e);
    if (uses >= 3) ++topology.non_manifold_edges;
    if (uses != 1) continue;
    ++topology.boundary_edges;
    const auto a = std::uint32_t(edges.keys[e] >> 32), b = std::uint32_t(edges.keys[e]);
    on_boundary[a] = on_boundary[b] = true;
    loops.join(a, b);
  }
  for (std::uint32_t v = 0; v < vertex_count; ++v) {
    if (on_boundary[v] && loops.find(v) == v) ++topology.holes;
  }
  return topology;
}

}  // namespace hatchlight::scene
