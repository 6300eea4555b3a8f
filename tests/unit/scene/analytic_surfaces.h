#pragma once
// Analytic surfaces as meshes for the curvature and hatch-chart tests: grids with exact normals.
#include <cmath>
#include <functional>

#include <glm/glm.hpp>

#include "scene/mesh.h"

namespace hatchlight::testing {

// A grid (columns x rows quads) of `point(s, t)` for s, t in [0, 1], normals from `normal`;
// `wrap_s`: the last column joins the first (a closed loop around).
inline scene::Mesh grid_mesh(int columns, int rows, bool wrap_s,
                             const std::function<glm::vec3(float, float)>& point,
                             const std::function<glm::vec3(float, float)>& normal) {
  scene::Mesh mesh;
  const int stored_columns = wrap_s ? columns : columns + 1;
  for (int j = 0; j <= rows; ++j) {
    for (int i = 0; i < stored_columns; ++i) {
      const float s = float(i) / float(columns), t = float(j) / float(rows);
      mesh.vertices.push_back({point(s, t), glm::normalize(normal(s, t)), glm::vec2(0.0f)});
    }
  }
  auto index = [&](int i, int j) { return std::uint32_t(j * stored_columns + i % stored_columns); };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < columns; ++i) {
      const std::uint32_t a = index(i, j), b = index(i + 1, j), c = index(i + 1, j + 1),
                          d = index(i, j + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
    }
  }
  return mesh;
}

// Around y, radius r, height h; outward normals; s around, t along.
inline scene::Mesh cylinder_mesh(float radius_m, float height_m, int around, int along) {
  auto point = [=](float s, float t) {
    const float a = 6.2831853f * s;
    return glm::vec3(radius_m * std::cos(a), height_m * (t - 0.5f), -radius_m * std::sin(a));
  };
  auto normal = [](float s, float) {
    const float a = 6.2831853f * s;
    return glm::vec3(std::cos(a), 0.0f, -std::sin(a));
  };
  return grid_mesh(around, along, true, point, normal);
}

// Latitude-longitude sphere, poles on y left out (t from 0.05 to 0.95), outward normals.
inline scene::Mesh sphere_mesh(float radius_m, int around, int along) {
  auto direction = [](float s, float t) {
    const float a = 6.2831853f * s, polar = 3.14159265f * (0.05f + 0.9f * t);
    return glm::vec3(std::sin(polar) * std::cos(a), -std::cos(polar),
                     -std::sin(polar) * std::sin(a));
  };
  return grid_mesh(
      around, along, true, [=](float s, float t) { return radius_m * direction(s, t); }, direction);
}

// A corrugated cylinder around y: radius r(y) = radius + ripple cos(2 pi y / wavelength), height
// h, outward normals; s around, t along.
inline scene::Mesh corrugated_cylinder_mesh(float radius_m, float ripple_m, float wavelength_m,
                                            float height_m, int around, int along) {
  auto radius_at = [=](float y) {
    return radius_m + ripple_m * std::cos(6.2831853f * y / wavelength_m);
  };
  auto slope_at = [=](float y) {  // dr / dy
    return -ripple_m * 6.2831853f / wavelength_m * std::sin(6.2831853f * y / wavelength_m);
  };
  auto point = [=](float s, float t) {
    const float a = 6.2831853f * s, y = height_m * (t - 0.5f);
    return glm::vec3(radius_at(y) * std::cos(a), y, -radius_at(y) * std::sin(a));
  };
  auto normal = [=](float s, float t) {
    const float a = 6.2831853f * s, y = height_m * (t - 0.5f);
    return glm::vec3(std::cos(a), -slope_at(y), -std::sin(a));
  };
  return grid_mesh(around, along, true, point, normal);
}

// z = a x^2 - b y^2 over [-half, half]^2, normal +z-ish: curvature -2a along x, +2b along y at 0.
inline scene::Mesh saddle_mesh(float a, float b, float half_m, int cells) {
  auto point = [=](float s, float t) {
    const float x = half_m * (2.0f * s - 1.0f), y = half_m * (2.0f * t - 1.0f);
    return glm::vec3(x, y, a * x * x - b * y * y);
  };
  auto normal = [=](float s, float t) {
    const float x = half_m * (2.0f * s - 1.0f), y = half_m * (2.0f * t - 1.0f);
    return glm::vec3(-2.0f * a * x, 2.0f * b * y, 1.0f);
  };
  return grid_mesh(cells, cells, false, point, normal);
}

}  // namespace hatchlight::testing
