#include "shadows/edge_adjacency.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace hatchlight::shadows {
namespace {

// Grid cells of the weld tolerance: a vertex's match can only be in its own or a
// neighbouring cell, so welding is linear in the vertex count.
// 64-bit cell indices: a tiny tolerance over a large mesh would overflow 32 bits.
using Cell = std::array<int64_t, 3>;
struct CellHash {
  size_t operator()(const Cell& c) const {
    return size_t(uint64_t(c[0]) * 73856093u ^ uint64_t(c[1]) * 19349663u ^
                  uint64_t(c[2]) * 83492791u);
  }
};

std::vector<uint32_t> weld(const std::vector<glm::vec3>& positions, float tolerance_m,
                           std::vector<glm::vec3>& welded) {
  // Any cell at least as large as the tolerance works; the floor keeps exact welding
  // (tolerance 0) finite.
  const double cell_m = std::max(double(tolerance_m), 1e-9);
  std::unordered_map<Cell, std::vector<uint32_t>, CellHash> cells;
  std::vector<uint32_t> remap(positions.size());
  for (size_t i = 0; i < positions.size(); ++i) {
    const glm::vec3& p = positions[i];
    const Cell cell{int64_t(std::floor(double(p.x) / cell_m)),
                    int64_t(std::floor(double(p.y) / cell_m)),
                    int64_t(std::floor(double(p.z) / cell_m))};
    uint32_t match = UINT32_MAX;
    for (int dz = -1; dz <= 1 && match == UINT32_MAX; ++dz) {
      for (int dy = -1; dy <= 1 && match == UINT32_MAX; ++dy) {
        for (int dx = -1; dx <= 1 && match == UINT32_MAX; ++dx) {
          auto found = cells.find(Cell{cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (found == cells.end()) continue;
          for (uint32_t candidate : found->second) {
            if (glm::distance(welded[candidate], p) <= tolerance_m) {
              match = candidate;
              break;
            }
          }
        }
      }
    }
    if (match == UINT32_MAX) {
      match = uint32_t(welded.size());
      welded.push_back(p);
      cells[cell].push_back(match);
    }
    remap[i] = match;
  }
  return remap;
}

}  // namespace

EdgeAdjacency::EdgeAdjacency(const std::vector<glm::vec3>& positions,
                             const std::vector<uint32_t>& indices, float weld_tolerance_m) {
  const std::vector<uint32_t> remap = weld(positions, weld_tolerance_m, positions_);
  struct DirectedUse {
    uint64_t key;
    EdgeUse use;
  };
  std::vector<DirectedUse> uses;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    glm::uvec3 tri(remap[indices[t]], remap[indices[t + 1]], remap[indices[t + 2]]);
    if (tri.x == tri.y || tri.y == tri.z || tri.z == tri.x) continue;  // collapsed by welding
    const uint32_t kept = uint32_t(triangles_.size());
    triangles_.push_back(tri);
    source_triangle_.push_back(uint32_t(t / 3));
    triangle_normals_.push_back(
        glm::cross(positions_[tri.y] - positions_[tri.x], positions_[tri.z] - positions_[tri.x]));
    for (int k = 0; k < 3; ++k) {
      uint32_t from = tri[k], to = tri[(k + 1) % 3];
      uint32_t low = std::min(from, to), high = std::max(from, to);
      uses.push_back({(uint64_t(low) << 32) | high, {kept, int8_t(from == low ? 1 : -1)}});
    }
  }
  std::sort(uses.begin(), uses.end(),
            [](const DirectedUse& x, const DirectedUse& y) { return x.key < y.key; });
  edge_offsets_.push_back(0);
  for (size_t i = 0; i < uses.size();) {
    size_t end = i;
    int orientation_sum = 0;
    while (end < uses.size() && uses[end].key == uses[i].key) {
      edge_uses_.push_back(uses[end].use);
      orientation_sum += uses[end].use.orientation;
      ++end;
    }
    edges_.push_back(glm::uvec2(uint32_t(uses[i].key >> 32), uint32_t(uses[i].key)));
    edge_offsets_.push_back(uint32_t(edge_uses_.size()));
    const size_t sheets = end - i;
    open_edges_ += sheets == 1;
    non_manifold_edges_ += sheets > 2;
    closed_ = closed_ && orientation_sum == 0;
    i = end;
  }
}

void EdgeAdjacency::triangle_weights(const glm::vec4& light, std::vector<int8_t>& weights) const {
  weights.resize(triangles_.size());
  const glm::vec3 light_xyz(light);
  for (size_t t = 0; t < triangles_.size(); ++t) {
    // Towards the light from the triangle: (L - p) for a point light, the direction itself
    // for a directional one (w = 0 drops p).
    const glm::vec3 to_light = light_xyz - light.w * positions_[triangles_[t].x];
    const bool facing = glm::dot(triangle_normals_[t], to_light) > 0.0f;
    weights[t] = facing ? 1 : (closed_ ? 0 : -1);
  }
}

void EdgeAdjacency::silhouette(const std::vector<int8_t>& weights,
                               std::vector<SilhouetteEdge>& edges) const {
  edges.clear();
  for (size_t e = 0; e < edges_.size(); ++e) {
    int multiplicity = 0;
    for (uint32_t u = edge_offsets_[e]; u < edge_offsets_[e + 1]; ++u) {
      multiplicity += edge_uses_[u].orientation * weights[edge_uses_[u].triangle];
    }
    if (multiplicity != 0) edges.push_back({edges_[e].x, edges_[e].y, multiplicity});
  }
}

}  // namespace hatchlight::shadows
