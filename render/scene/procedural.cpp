#include "scene/procedural.h"

#include <cmath>

#include <glm/gtc/constants.hpp>

namespace hatchlight::scene {
namespace {

glm::vec3 trefoil_point(float t) {
  return {std::sin(t) + 2.0f * std::sin(2.0f * t), std::cos(t) - 2.0f * std::cos(2.0f * t),
          -std::sin(3.0f * t)};
}

// Rounds a tile count so a closed parameter direction tiles the hatch texture exactly.
float whole_tiles(float length_m, float strokes_per_m) {
  return std::max(1.0f, std::round(length_m * strokes_per_m));
}

}  // namespace

Mesh make_trefoil_knot(const TrefoilParams& params) {
  const int along = params.segments_along;
  const int around = params.segments_around;
  const float two_pi = glm::two_pi<float>();

  std::vector<glm::vec3> centre(static_cast<size_t>(along));
  float curve_length_m = 0.0f;
  for (int i = 0; i < along; ++i) {
    centre[i] = params.knot_scale_m * trefoil_point(two_pi * float(i) / float(along));
    if (i > 0) curve_length_m += glm::length(centre[i] - centre[i - 1]);
  }
  curve_length_m += glm::length(centre[0] - centre[along - 1]);

  // Parallel transport frame; the leftover twist at the closing seam is spread evenly.
  std::vector<glm::vec3> tangent(along), normal(along);
  for (int i = 0; i < along; ++i) {
    tangent[i] = glm::normalize(centre[(i + 1) % along] - centre[(i + along - 1) % along]);
  }
  glm::vec3 seed = std::abs(tangent[0].y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  normal[0] = glm::normalize(glm::cross(glm::cross(tangent[0], seed), tangent[0]));
  for (int i = 1; i < along; ++i) {
    glm::vec3 n = normal[i - 1] - tangent[i] * glm::dot(normal[i - 1], tangent[i]);
    normal[i] = glm::normalize(n);
  }
  glm::vec3 closing = normal[along - 1] - tangent[0] * glm::dot(normal[along - 1], tangent[0]);
  closing = glm::normalize(closing);
  float twist = std::atan2(glm::dot(glm::cross(closing, normal[0]), tangent[0]),
                           glm::dot(closing, normal[0]));

  const float tiles_along = whole_tiles(curve_length_m, params.strokes_per_m);
  const float tiles_around = whole_tiles(two_pi * params.tube_radius_m, params.strokes_per_m);

  Mesh mesh;
  mesh.vertices.reserve(size_t(along + 1) * size_t(around + 1));
  for (int i = 0; i <= along; ++i) {
    int k = i % along;
    float fraction = float(i) / float(along);
    // The last ring closes the loop: it is the first ring again (the transported frame there,
    // turned by the whole twist, is normal[0]), so the seam has no crack.
    float roll = i == along ? 0.0f : twist * fraction;
    glm::vec3 n0 = normal[k] * std::cos(roll) + glm::cross(tangent[k], normal[k]) * std::sin(roll);
    glm::vec3 b0 = glm::cross(tangent[k], n0);
    for (int j = 0; j <= around; ++j) {
      float angle = two_pi * float(j) / float(around);
      glm::vec3 radial = n0 * std::cos(angle) + b0 * std::sin(angle);
      mesh.vertices.push_back({centre[k] + params.tube_radius_m * radial,
                               radial,
                               {fraction * tiles_along, float(j) / float(around) * tiles_around}});
    }
  }
  const uint32_t row = uint32_t(around + 1);
  for (int i = 0; i < along; ++i) {
    for (int j = 0; j < around; ++j) {
      uint32_t a = uint32_t(i) * row + uint32_t(j), b = a + row;
      mesh.indices.insert(mesh.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  }
  return mesh;
}

Mesh make_disc(const DiscParams& params) {
  Mesh mesh;
  const glm::vec3 up(0, 1, 0);
  mesh.vertices.push_back({glm::vec3(0.0f), up, glm::vec2(0.0f)});
  for (int r = 1; r <= params.rings; ++r) {
    float radius = params.radius_m * float(r) / float(params.rings);
    for (int s = 0; s < params.segments_around; ++s) {
      float angle = glm::two_pi<float>() * float(s) / float(params.segments_around);
      glm::vec3 p(radius * std::cos(angle), 0.0f, radius * std::sin(angle));
      mesh.vertices.push_back({p, up, glm::vec2(p.x, p.z) * params.strokes_per_m});
    }
  }
  const uint32_t n = uint32_t(params.segments_around);
  auto ring_vertex = [n](int ring, uint32_t s) { return 1 + uint32_t(ring - 1) * n + (s % n); };
  for (uint32_t s = 0; s < n; ++s) {
    mesh.indices.insert(mesh.indices.end(), {0, ring_vertex(1, s + 1), ring_vertex(1, s)});
  }
  for (int r = 1; r < params.rings; ++r) {
    for (uint32_t s = 0; s < n; ++s) {
      uint32_t a = ring_vertex(r, s), b = ring_vertex(r, s + 1);
      uint32_t c = ring_vertex(r + 1, s), d = ring_vertex(r + 1, s + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});
    }
  }
  return mesh;
}

Mesh make_sphere(const SphereParams& params) {
  Mesh mesh;
  const int around = params.segments_around, rings = params.rings;
  const float tiles_around =
      whole_tiles(glm::two_pi<float>() * params.radius_m, params.strokes_per_m);
  const float tiles_up = std::max(1.0f, glm::pi<float>() * params.radius_m * params.strokes_per_m);
  for (int r = 0; r <= rings; ++r) {
    float polar = glm::pi<float>() * float(r) / float(rings);
    for (int a = 0; a <= around; ++a) {
      float azimuth = glm::two_pi<float>() * float(a) / float(around);
      glm::vec3 n(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                  std::sin(polar) * std::sin(azimuth));
      mesh.vertices.push_back(
          {params.radius_m * n,
           n,
           {float(a) / float(around) * tiles_around, float(r) / float(rings) * tiles_up}});
    }
  }
  const uint32_t row = uint32_t(around + 1);
  for (int r = 0; r < rings; ++r) {
    for (int a = 0; a < around; ++a) {
      uint32_t i = uint32_t(r) * row + uint32_t(a), below = i + row;
      // Counter-clockwise seen from outside.
      mesh.indices.insert(mesh.indices.end(), {i, i + 1, below, i + 1, below + 1, below});
    }
  }
  return mesh;
}

Mesh make_plane(const PlaneParams& params) {
  Mesh mesh;
  const int n = params.divisions;
  for (int zi = 0; zi <= n; ++zi) {
    for (int xi = 0; xi <= n; ++xi) {
      glm::vec3 p((float(xi) / float(n) - 0.5f) * params.size_x_m, 0.0f,
                  (float(zi) / float(n) - 0.5f) * params.size_z_m);
      mesh.vertices.push_back({p, {0, 1, 0}, glm::vec2(p.x, p.z) * params.strokes_per_m});
    }
  }
  const uint32_t row = uint32_t(n + 1);
  for (int zi = 0; zi < n; ++zi) {
    for (int xi = 0; xi < n; ++xi) {
      uint32_t i = uint32_t(zi) * row + uint32_t(xi), next = i + row;
      mesh.indices.insert(mesh.indices.end(), {i, next, i + 1, i + 1, next, next + 1});
    }
  }
  return mesh;
}

Mesh make_box(const BoxParams& params) {
  Mesh mesh;
  const glm::vec3 half = 0.5f * params.size_m;
  // Each face: its normal and two in-plane axes (u × v = normal, so the quad winds outwards).
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
  for (const auto& [normal, u, v] : faces) {
    const uint32_t first = uint32_t(mesh.vertices.size());
    for (const glm::vec2 corner :
         {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
      const glm::vec3 p = half * (normal + corner.x * u + corner.y * v);
      mesh.vertices.push_back(
          {p, normal, glm::vec2(glm::dot(p, u), glm::dot(p, v)) * params.strokes_per_m});
    }
    mesh.indices.insert(mesh.indices.end(),
                        {first, first + 1, first + 2, first, first + 2, first + 3});
  }
  return mesh;
}

Mesh make_triangle_mesh(std::span<const glm::vec3> vertices_m,
                        std::span<const std::array<uint32_t, 3>> triangles, float strokes_per_m) {
  Mesh mesh;
  for (const std::array<uint32_t, 3>& triangle : triangles) {
    const glm::vec3 a = vertices_m[triangle[0]], b = vertices_m[triangle[1]],
                    c = vertices_m[triangle[2]];
    const glm::vec3 cross = glm::cross(b - a, c - a);
    const float length = glm::length(cross);
    const glm::vec3 normal =
        length > 0.0f && std::isfinite(length) ? cross / length : glm::vec3(0, 1, 0);
    // Hatch coordinates: the two axes of the plane the normal points least along.
    const glm::vec3 n = glm::abs(normal);
    const int drop = n.x >= n.y && n.x >= n.z ? 0 : (n.y >= n.z ? 1 : 2);
    const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
    for (const glm::vec3& p : {a, b, c}) {
      mesh.indices.push_back(uint32_t(mesh.vertices.size()));
      mesh.vertices.push_back({p, normal, glm::vec2(p[u], p[v]) * strokes_per_m});
    }
  }
  return mesh;
}

// Each in the order its make_* above emits them.
MeshSize mesh_size(const BoxParams&) { return {6 * 4, 6 * 2}; }

MeshSize mesh_size(const SphereParams& params) {
  const std::uint64_t rings = std::uint64_t(params.rings),
                      around = std::uint64_t(params.segments_around);
  return {(rings + 1) * (around + 1), rings * around * 2};
}

MeshSize mesh_size(const PlaneParams& params) {
  const std::uint64_t n = std::uint64_t(params.divisions);
  return {(n + 1) * (n + 1), n * n * 2};
}

MeshSize mesh_size(const TrefoilParams& params) {
  const std::uint64_t along = std::uint64_t(params.segments_along),
                      around = std::uint64_t(params.segments_around);
  return {(along + 1) * (around + 1), along * around * 2};
}

MeshSize mesh_size(const DiscParams& params) {
  // The centre and a ring of points per ring; a fan round the centre, two per quad outside.
  const std::uint64_t rings = std::uint64_t(params.rings),
                      around = std::uint64_t(params.segments_around);
  return {1 + rings * around, around + (rings - 1) * around * 2};
}

MeshSize triangle_mesh_size(std::size_t triangle_count) {
  return {3 * std::uint64_t(triangle_count), std::uint64_t(triangle_count)};
}

}  // namespace hatchlight::scene
