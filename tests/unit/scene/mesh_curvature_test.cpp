// The principal curvatures and the hatch field on analytic surfaces: a cylinder's greatest
// curvature runs around it (1/r, 0 along the axis), a sphere is umbilic (the field is the
// fallback: around up in the tangent plane), a saddle's principal directions are its axes with the
// curvatures of z = a x^2 - b y^2, and a plane's field is the fallback exactly.
#include "scene/mesh_curvature.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analytic_surfaces.h"

namespace hatchlight::scene {
namespace {

using testing::cylinder_mesh;
using testing::saddle_mesh;
using testing::sphere_mesh;

// The angle between two lines (sign-free), degrees.
double line_angle_deg(const glm::vec3& a, const glm::vec3& b) {
  const double c = std::abs(double(glm::dot(glm::normalize(a), glm::normalize(b))));
  return glm::degrees(std::acos(std::min(c, 1.0)));
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0.0 : values[values.size() / 2];
}

TEST(MeshCurvature, CylinderCurvesMostAroundItsAxis) {
  const float radius_m = 0.5f;
  const Mesh mesh = cylinder_mesh(radius_m, 2.0f, 48, 24);
  const PrincipalCurvatures curvatures = estimate_principal_curvatures(mesh);
  const std::vector<glm::vec3> field = hatch_direction_field(mesh, curvatures);
  int checked = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3& p = mesh.vertices[i].position_m;
    if (std::abs(p.y) > 0.8f) continue;  // the open ends' one-sided estimates
    ++checked;
    EXPECT_NEAR(curvatures.major_per_m[i], 1.0f / radius_m, 0.05f / radius_m) << i;
    EXPECT_NEAR(curvatures.minor_per_m[i], 0.0f, 0.05f / radius_m) << i;
    const glm::vec3 around = glm::normalize(glm::cross(glm::vec3(0, 1, 0), p));
    EXPECT_LT(line_angle_deg(curvatures.major_direction[i], around), 2.0) << i;
    EXPECT_LT(line_angle_deg(field[i], around), 2.0) << i;
    EXPECT_NEAR(glm::dot(field[i], mesh.vertices[i].normal), 0.0f, 1e-3f) << "tangent";
  }
  EXPECT_GT(checked, 500);
}

TEST(MeshCurvature, SphereIsUmbilicSoTheFieldFallsBackToAroundUp) {
  const float radius_m = 2.0f;
  const Mesh mesh = sphere_mesh(radius_m, 64, 32);
  const PrincipalCurvatures curvatures = estimate_principal_curvatures(mesh);
  const std::vector<glm::vec3> field = hatch_direction_field(mesh, curvatures);
  std::vector<double> off_fallback, anisotropy;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3 n = mesh.vertices[i].normal;
    if (std::abs(n.y) > 0.95f) continue;  // the cut-off poles' rims
    EXPECT_NEAR(curvatures.major_per_m[i], 1.0f / radius_m, 0.1f / radius_m) << i;
    anisotropy.push_back(std::abs(curvatures.major_per_m[i]) - std::abs(curvatures.minor_per_m[i]));
    // Where the fallback itself turns from around up to x (30 degrees from the poles) smoothing
    // blends.
    if (std::abs(n.y) > 0.8f) continue;
    off_fallback.push_back(line_angle_deg(field[i], fallback_hatch_direction(n, {0, 1, 0})));
  }
  const glm::vec3 on_equator = fallback_hatch_direction({1, 0, 0}, {0, 1, 0});
  EXPECT_LT(line_angle_deg(on_equator, {0, 0, 1}), 1e-3) << "around up where up is tangent";
  EXPECT_LT(median(anisotropy) * radius_m, 0.05) << "a sphere's curvatures are equal";
  EXPECT_LT(median(off_fallback), 1.0);
  EXPECT_LT(*std::max_element(off_fallback.begin(), off_fallback.end()), 10.0);
}

TEST(MeshCurvature, SaddleFollowsItsStrongerAxis) {
  const float a = 1.0f, b = 0.25f;  // curvature -2 along x, +0.5 along y at the centre
  const Mesh mesh = saddle_mesh(a, b, 0.2f, 40);
  const PrincipalCurvatures curvatures = estimate_principal_curvatures(mesh);
  const std::vector<glm::vec3> field = hatch_direction_field(mesh, curvatures);
  std::size_t centre = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (glm::length(mesh.vertices[i].position_m) < glm::length(mesh.vertices[centre].position_m))
      centre = i;
  }
  EXPECT_NEAR(curvatures.major_per_m[centre], -2.0f * a, 0.05f);
  EXPECT_NEAR(curvatures.minor_per_m[centre], 2.0f * b, 0.05f);
  EXPECT_LT(line_angle_deg(curvatures.major_direction[centre], {1, 0, 0}), 2.0);
  EXPECT_LT(line_angle_deg(field[centre], {1, 0, 0}), 2.0);
}

// A corrugated cylinder's strokes run along it on its crests and troughs (there the ripple
// bends more than the cylinder) and around it between them: bands a few rows wide on a coarse
// mesh, as a low-poly model's brows and cheeks are. Smoothing by rings blurred them into one
// another; by distance, with a clear form holding its own line, the field keeps to them.
TEST(MeshCurvature, CoarseBandsKeepTheirOwnDirection) {
  const float radius_m = 0.5f, ripple_m = 0.1f, wavelength_m = 1.0f, height_m = 2.0f;
  const Mesh mesh =
      testing::corrugated_cylinder_mesh(radius_m, ripple_m, wavelength_m, height_m, 24, 20);
  const std::vector<glm::vec3> field =
      hatch_direction_field(mesh, estimate_principal_curvatures(mesh));
  constexpr float kTwoPi = 6.2831853f;
  std::size_t clear = 0, along_form = 0;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const glm::vec3& p = mesh.vertices[i].position_m;
    if (std::abs(p.y) > 0.8f) continue;  // the open ends' one-sided estimates
    const float phase = kTwoPi * p.y / wavelength_m;
    const float slope = -ripple_m * kTwoPi / wavelength_m * std::sin(phase);
    const float bend =
        -ripple_m * kTwoPi * kTwoPi / (wavelength_m * wavelength_m) * std::cos(phase);
    const float stretch = std::sqrt(1.0f + slope * slope);
    const float meridian_per_m = std::abs(bend) / (stretch * stretch * stretch);
    const float parallel_per_m = 1.0f / (glm::length(glm::vec2(p.x, p.z)) * stretch);
    if (std::max(meridian_per_m, parallel_per_m) < 2.0f * std::min(meridian_per_m, parallel_per_m))
      continue;  // not clearly one way
    const glm::vec3 around = glm::normalize(glm::cross(glm::vec3(0, 1, 0), p));
    const glm::vec3 along = glm::normalize(glm::cross(mesh.vertices[i].normal, around));
    ++clear;
    along_form += line_angle_deg(field[i], meridian_per_m > parallel_per_m ? along : around) < 10.0;
  }
  std::printf("corrugated cylinder: %zu of %zu clear vertices within 10 degrees\n", along_form,
              clear);
  ASSERT_GT(clear, 100u);
  EXPECT_GE(double(along_form), 0.9 * double(clear));
}

TEST(MeshCurvature, PlaneIsFlatSoTheFieldIsTheFallback) {
  Mesh mesh = saddle_mesh(0.0f, 0.0f, 1.0f, 8);  // z = 0, normal +z: around up (y) is x
  const PrincipalCurvatures curvatures = estimate_principal_curvatures(mesh);
  const std::vector<glm::vec3> field = hatch_direction_field(mesh, curvatures);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    EXPECT_NEAR(curvatures.major_per_m[i], 0.0f, 1e-5f);
    EXPECT_LT(line_angle_deg(field[i], {1, 0, 0}), 1e-2) << i;
  }
  // Up along the normal: x instead.
  EXPECT_LT(line_angle_deg(fallback_hatch_direction({0, 1, 0}, {0, 1, 0}), {1, 0, 0}), 1e-3);
}

TEST(MeshCurvature, NeighboursAcrossSharedEdgesOnly) {
  const Mesh mesh = saddle_mesh(0.0f, 0.0f, 1.0f, 1);  // two triangles, one shared edge
  const auto neighbours = triangle_neighbours(mesh);
  ASSERT_EQ(neighbours.size(), 2u);
  int shared = 0;
  for (const auto& triangle : neighbours) {
    for (std::int32_t other : triangle) shared += other >= 0;
  }
  EXPECT_EQ(shared, 2);
  EXPECT_EQ(neighbours[0][2], 1);  // 0's edge from corner 2 (c -> a) is 1's edge a -> c
}

}  // namespace
}  // namespace hatchlight::scene
