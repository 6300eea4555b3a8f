#pragma once
// What a triangle mesh is, edge by edge: closed or open (boundary edges, holes), manifold or not
// (edges of three or more triangles), and in how many connected pieces. Measured once for a
// model (mesh_repair.h) and kept on its object; generated shapes leave it unknown.
#include <cstdint>
#include <vector>

namespace hatchlight::scene {

struct MeshTopology {
  bool known = false;  // measured (a model's); generated shapes are closed or open by design
  std::uint64_t components = 0;          // pieces joined by edges of two triangles
  std::uint64_t boundary_edges = 0;      // of one triangle
  std::uint64_t holes = 0;               // boundary loops (loops sharing a vertex count once)
  std::uint64_t non_manifold_edges = 0;  // of three or more triangles
  std::uint64_t non_orientable_components = 0;  // no winding agrees along every edge (Möbius)

  // Bounds a volume: every edge between exactly two triangles that run it opposite ways.
  bool closed() const {
    return known && boundary_edges == 0 && non_manifold_edges == 0 &&
           non_orientable_components == 0;
  }
  bool manifold() const { return known && non_manifold_edges == 0; }
  bool operator==(const MeshTopology&) const = default;
};

// The triangles' undirected edges, each with the triangles that use it.
struct TriangleEdges {
  struct Use {
    std::uint32_t triangle;
    bool forward;  // the triangle runs the edge from its lower vertex index to its higher
  };
  std::vector<std::uint64_t> keys;     // (lower << 32) | higher, ascending
  std::vector<std::uint32_t> offsets;  // uses of edge e: [offsets[e], offsets[e + 1])
  std::vector<Use> uses;

  std::size_t count() const { return keys.size(); }
  std::uint32_t use_count(std::size_t e) const { return offsets[e + 1] - offsets[e]; }
};

TriangleEdges triangle_edges(const std::vector<std::uint32_t>& indices);

// Counts edges and holes; `components` and `non_orientable_components` come from the
// orientation pass (mesh_repair.cpp), which finds them as it walks.
MeshTopology measure_topology(const TriangleEdges& edges, std::uint32_t vertex_count,
                              std::uint64_t components, std::uint64_t non_orientable_components);

}  // namespace hatchlight::scene
