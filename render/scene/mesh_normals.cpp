#include "scene/mesh_normals.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hatchlight::scene {
namespace {

// Union-find over the triangles round one vertex.
std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

float corner_angle(const glm::vec3& at, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 u = b - at, v = c - at;
  const float lengths = glm::length(u) * glm::length(v);
  return lengths > 0.0f ? std::acos(std::clamp(glm::dot(u, v) / lengths, -1.0f, 1.0f)) : 0.0f;
}

}  // namespace

Mesh smooth_normals(const std::vector<glm::vec3>& positions,
                    const std::vector<std::uint32_t>& indices, float crease_angle_deg) {
  const std::size_t triangles = indices.size() / 3;
  const float cos_crease = std::cos(glm::radians(crease_angle_deg));
  std::vector<glm::vec3> face_normals(triangles);
  for (std::size_t t = 0; t < triangles; ++t) {
    const glm::vec3 &a = positions[indices[3 * t]], &b = positions[indices[3 * t + 1]],
                    &c = positions[indices[3 * t + 2]];
    const glm::vec3 cross = glm::cross(b - a, c - a);
    const float length = glm::length(cross);
    face_normals[t] = length > 0.0f ? cross / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  // The corners at each vertex (CSR), corner = 3 * triangle + k.
  std::vector<std::uint32_t> first(positions.size() + 1, 0);
  for (std::uint32_t index : indices) ++first[index + 1];
  for (std::size_t v = 0; v < positions.size(); ++v) first[v + 1] += first[v];
  std::vector<std::uint32_t> corners(indices.size());
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t i = 0; i < indices.size(); ++i) corners[fill[indices[i]]++] = std::uint32_t(i);
  }
  Mesh mesh;
  mesh.indices.assign(indices.size(), 0);
  mesh.vertices.reserve(positions.size());
  std::vector<std::uint32_t> parent;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> by_neighbour;  // (other vertex, local)
  std::vector<glm::vec3> sums;
  std::vector<std::uint32_t> group_vertex;
  for (std::size_t v = 0; v < positions.size(); ++v) {
    const std::uint32_t begin = first[v], count = first[v + 1] - begin;
    if (count == 0) continue;
    parent.resize(count);
    std::iota(parent.begin(), parent.end(), 0u);
    // Triangles round v that share an edge from v share its other end.
    by_neighbour.clear();
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint32_t corner = corners[begin + i], t = corner / 3, k = corner % 3;
      by_neighbour.push_back({indices[3 * t + (k + 1) % 3], i});
      by_neighbour.push_back({indices[3 * t + (k + 2) % 3], i});
    }
    std::sort(by_neighbour.begin(), by_neighbour.end());
    for (std::size_t j = 1; j < by_neighbour.size(); ++j) {
      if (by_neighbour[j].first != by_neighbour[j - 1].first) continue;
      const std::uint32_t i0 = by_neighbour[j - 1].second, i1 = by_neighbour[j].second;
      const std::uint32_t t0 = corners[begin + i0] / 3, t1 = corners[begin + i1] / 3;
      if (glm::dot(face_normals[t0], face_normals[t1]) >= cos_crease) {
        parent[find_root(parent, i0)] = find_root(parent, i1);
      }
    }
    sums.assign(count, glm::vec3(0.0f));
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint32_t corner = corners[begin + i], t = corner / 3, k = corner % 3;
      const float weight = corner_angle(positions[v], positions[indices[3 * t + (k + 1) % 3]],
                                        positions[indices[3 * t + (k + 2) % 3]]);
      sums[find_root(parent, i)] += weight * face_normals[t];
    }
    group_vertex.assign(count, ~0u);
    for (std::uint32_t i = 0; i < count; ++i) {
      const std::uint32_t root = find_root(parent, i), corner = corners[begin + i];
      if (group_vertex[root] == ~0u) {
        const float length = glm::length(sums[root]);
        const glm::vec3 normal = length > 0.0f ? sums[root] / length : face_normals[corner / 3];
        group_vertex[root] = std::uint32_t(mesh.vertices.size());
        mesh.vertices.push_back({positions[v], normal, glm::vec2(0.0f)});
      }
      mesh.indices[corner] = group_vertex[root];
    }
  }
  return mesh;
}

}  // namespace hatchlight::scene
