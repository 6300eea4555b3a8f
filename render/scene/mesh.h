#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::scene {

// Hatch tiles per metre of surface, unless a mesh's parameters say otherwise.
inline constexpr float kDefaultStrokesPerM = 2.2f;

// Hatch coordinates run in stroke units: one unit = one tonal-art-map tile, so a
// stroke keeps its size on screen wherever the surface goes (strokes stick to it).
struct Vertex {
  glm::vec3 position_m;
  glm::vec3 normal;
  glm::vec2 hatch_uv;
};

struct Mesh {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // triangles

  glm::vec3 bounds_min() const;
  glm::vec3 bounds_max() const;
  std::vector<glm::vec3> positions() const;  // each vertex's, in order
};

// How big a mesh is, known from a shape's parameters before it is made (procedural.h), so a
// scene can be refused before anything big is allocated (scene_totals.h).
struct MeshSize {
  std::uint64_t vertices = 0;
  std::uint64_t triangles = 0;

  // Its vertices and indices as the CPU holds them; the GPU copy is the same size.
  std::uint64_t bytes() const {
    return vertices * sizeof(Vertex) + triangles * 3 * sizeof(std::uint32_t);
  }
  MeshSize& operator+=(const MeshSize& other) {
    vertices += other.vertices;
    triangles += other.triangles;
    return *this;
  }
  bool operator==(const MeshSize&) const = default;
};

// The size of a mesh already made.
MeshSize size_of(const Mesh& mesh);

struct Aabb {
  glm::vec3 min_m{0.0f};
  glm::vec3 max_m{0.0f};
  glm::vec3 centre() const { return 0.5f * (min_m + max_m); }
  float radius_m() const { return 0.5f * glm::length(max_m - min_m); }
  void expand(const glm::vec3& point);
  static Aabb empty();
};

// The eight corners transformed; the box of those.
Aabb transform_bounds(const Aabb& box, const glm::mat4& transform);

}  // namespace hatchlight::scene
