#pragma once
// Edge adjacency of a triangle mesh for shadow-volume silhouettes, built once at load.
// Pure CPU (glm only): no GL, so it is tested on its own.
//
// Positions are welded first (seam duplicates of a UV sphere or a swept tube are distinct
// vertices with equal positions; without welding every seam edge would look open).
// Triangles that collapse under welding (a UV sphere's pole rows) are dropped.
//
// Silhouettes follow Kim et al. 2008 ("Robust stencil shadow volumes for non-manifold and
// open meshes"): each triangle gets a weight for the light, and an edge's signed
// multiplicity is the sum over its triangles of (orientation of the edge in the triangle,
// ±1) × (weight). The volume is then a sum of per-triangle prisms whose shared sides
// cancel, which is exact for any mesh:
//  * closed meshes (every edge's orientations cancel — manifold or not): weight 1 for
//    light-facing triangles, 0 otherwise; the usual silhouette, multiplicity ±1 on a
//    manifold, up to the number of sheets on a non-manifold edge;
//  * open meshes: weight +1 facing the light, −1 facing away (each triangle counted as a
//    two-sided occluder, as the shadow map sees it); open edges are silhouettes whenever
//    their triangle is, and a fold of two triangles facing opposite ways counts twice.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::shadows {

// A silhouette edge: the volume's side quad runs from a to b (welded indices) `count` times,
// reversed (b to a) when count < 0.
struct SilhouetteEdge {
  uint32_t a = 0;
  uint32_t b = 0;
  int count = 0;
};

class EdgeAdjacency {
 public:
  // `weld_tolerance_m`: vertices closer than this are one vertex.
  EdgeAdjacency(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices,
                float weld_tolerance_m);

  const std::vector<glm::vec3>& welded_positions() const { return positions_; }
  // Triangles kept after welding, as welded indices; source_triangle(t) is the index of
  // triangle t in the input (its unwelded corners are the caps' positions).
  const std::vector<glm::uvec3>& triangles() const { return triangles_; }
  uint32_t source_triangle(size_t t) const { return source_triangle_[t]; }
  size_t edge_count() const { return edge_offsets_.size() - 1; }
  size_t open_edge_count() const { return open_edges_; }                  // one triangle
  size_t non_manifold_edge_count() const { return non_manifold_edges_; }  // three or more
  // Every edge's orientations cancel: the mesh bounds a volume (non-manifold allowed).
  bool closed() const { return closed_; }

  // Per triangle: +1, 0 or −1 (see above) for a light at `light` in the mesh's space:
  // (position, 1) for a point light, (direction towards the light, 0) for a directional one.
  void triangle_weights(const glm::vec4& light, std::vector<int8_t>& weights) const;
  // The edges with non-zero multiplicity under `weights`.
  void silhouette(const std::vector<int8_t>& weights, std::vector<SilhouetteEdge>& edges) const;

 private:
  struct EdgeUse {
    uint32_t triangle;
    int8_t orientation;  // +1: the triangle runs a -> b, −1: b -> a
  };
  std::vector<glm::vec3> positions_;
  std::vector<glm::uvec3> triangles_;
  std::vector<uint32_t> source_triangle_;
  std::vector<glm::vec3> triangle_normals_;  // unnormalised, welded positions
  std::vector<glm::uvec2> edges_;            // a < b
  std::vector<uint32_t> edge_offsets_;       // uses of edge e: [offsets[e], offsets[e + 1])
  std::vector<EdgeUse> edge_uses_;
  size_t open_edges_ = 0;
  size_t non_manifold_edges_ = 0;
  bool closed_ = true;
};

}  // namespace hatchlight::shadows
