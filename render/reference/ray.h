#pragma once
// A ray segment and what it hit: the vocabulary of the BVH queries.
#include <cstdint>
#include <limits>

#include <glm/glm.hpp>

namespace hatchlight::reference {

// Points origin + t·direction for t in (t_min, t_max). `direction` need not be unit: a shadow
// ray to a light sample uses direction = sample − origin and t_max = 1.
struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};
  float t_min = 0.0f;
  float t_max = std::numeric_limits<float>::max();
};

struct Triangle {
  glm::vec3 a{0.0f};
  glm::vec3 b{0.0f};
  glm::vec3 c{0.0f};
};

inline constexpr uint32_t kNoTriangle = std::numeric_limits<uint32_t>::max();

// Barycentric weights are those of a, b and c, so the hit point can be rebuilt from the
// triangle's vertices (more precise than origin + t·direction far from the origin).
struct Hit {
  uint32_t triangle = kNoTriangle;  // index into the triangles the BVH was built from
  float t = std::numeric_limits<float>::max();
  glm::vec3 barycentric{0.0f};
  explicit operator bool() const { return triangle != kNoTriangle; }
};

}  // namespace hatchlight::reference
