// "Model only what the scene needs" (issue 14): the budget rule on numbers alone (projected area
// -> triangles, pixel size and distance -> error bound), and simplification itself on the shared
// real meshes (skipped when absent) and a generated dense sphere: the triangle count within the
// budget, the largest deviation of the original's vertices from the simplified surface within
// the bound, and an open mesh's border kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "model_test_files.h"
#include "scene/detail_budget.h"
#include "scene/mesh_simplify.h"
#include "scene/model_detail.h"
#include "scene/model_loading.h"

namespace hatchlight::scene {
namespace {

TEST(DetailBudget, OneTrianglePerEightPixelsAtLeastSixtyFour) {
  EXPECT_EQ(triangle_budget(8000.0), 1000u);
  EXPECT_EQ(triangle_budget(8001.0), 1001u);  // rounded up
  EXPECT_EQ(triangle_budget(10.0), kMinDrawnTriangles);
  EXPECT_EQ(triangle_budget(-5.0), kMinDrawnTriangles);
  EXPECT_EQ(triangle_budget(1280.0 * 720.0), 115200u);
}

TEST(DetailBudget, PixelFootprintGrowsWithDistanceAndShrinksWithResolution) {
  // 90° vertical field of view: the screen is 2 d high at distance d.
  EXPECT_NEAR(pixel_footprint_m(1.0, 1.0, 90.0, 200), 0.01, 1e-9);
  EXPECT_NEAR(pixel_footprint_m(0.5, 4.0, 90.0, 200), 0.02, 1e-9);
  EXPECT_NEAR(pixel_footprint_m(1.0, 1.0, 90.0, 400), 0.005, 1e-9);
}

TEST(DetailBudget, CoverageIsTheBoundingSpheresDiscClippedToTheScreen) {
  Camera camera;
  camera.eye_m = {0.0f, 0.0f, 10.0f};
  camera.fov_y_deg = 90.0f;
  const Aabb unit_cube{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};  // radius √3
  const ScreenCoverage far = screen_coverage(unit_cube, camera, 400, 200);
  const double r = std::sqrt(3.0), disc_px = std::tan(std::asin(r / 10.0)) * 100.0;
  EXPECT_NEAR(far.area_px2, std::numbers::pi * disc_px * disc_px, 1e-6 * far.area_px2);
  EXPECT_NEAR(far.nearest_m, 10.0 - r, 1e-5);
  camera.eye_m = {0.0f, 0.0f, 0.5f};  // inside the bounds
  EXPECT_EQ(screen_coverage(unit_cube, camera, 400, 200).area_px2, 400.0 * 200.0);
  const DetailTarget target = detail_target(far, Camera{.fov_y_deg = 90.0f}, 200);
  EXPECT_EQ(target.drawn_triangles, triangle_budget(far.area_px2));
  EXPECT_LT(target.caster_triangles, target.drawn_triangles);
  EXPECT_NEAR(target.drawn_error_m, pixel_footprint_m(0.5, far.nearest_m, 90.0, 200), 1e-12);
  EXPECT_NEAR(target.caster_error_m, 2.0 * target.drawn_error_m, 1e-12);
}

// uv_sphere with its seam and poles made of the very same positions (as a weld leaves them).
test::TestTriangles closed_sphere(int rings, int around) {
  test::TestTriangles sphere = test::uv_sphere(rings, around);
  for (int r = 0; r <= rings; ++r) {
    for (int a = 0; a <= around; ++a) {
      glm::vec3& p = sphere.positions[size_t(r * (around + 1) + a)];
      if (r == 0 || r == rings) p = {0.0f, r == 0 ? 1.0f : -1.0f, 0.0f};
      if (a == around) p = sphere.positions[size_t(r * (around + 1))];
    }
  }
  return sphere;
}

Mesh mesh_of(const test::TestTriangles& triangles);

TEST(DetailBudget, TrianglesFieldIsDrawnOverLoaded) {
  Scene scene;
  scene.objects.resize(2);
  scene.objects[0].mesh.indices.resize(3 * 12);   // a shape: drawn as loaded
  scene.objects[1].mesh.indices.resize(3 * 100);  // a model fitted from 5000
  scene.objects[1].loaded_triangles = 5000;
  EXPECT_EQ(triangles_field(scene), "112/5012");
}

Mesh mesh_of(const test::TestTriangles& triangles) {
  Mesh mesh;
  for (const glm::vec3& p : triangles.positions) {
    mesh.vertices.push_back({p, glm::normalize(p), glm::vec2(0.0f)});
  }
  mesh.indices = triangles.indices;
  return mesh;
}

double point_triangle_distance(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                               const glm::vec3& c) {
  // Ericson, Real-Time Collision Detection 5.1.5: the closest point by Voronoi region.
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::distance(p, a);
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::distance(p, b);
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::distance(p, a + ab * (d1 / (d1 - d3)));
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::distance(p, c);
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::distance(p, a + ac * (d2 / (d2 - d6)));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    return glm::distance(p, b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))));
  }
  const float denominator = 1.0f / (va + vb + vc);
  return glm::distance(p, a + ab * (vb * denominator) + ac * (vc * denominator));
}

// Hausdorff-like, one way: the largest distance from (a sample of) the original's vertices to
// the simplified surface, by brute force over its triangles.
double max_deviation(const Mesh& original, const Mesh& simplified, size_t samples = 600) {
  double worst = 0.0;
  const size_t step = std::max<size_t>(1, original.vertices.size() / samples);
  for (size_t v = 0; v < original.vertices.size(); v += step) {
    const glm::vec3& p = original.vertices[v].position_m;
    double nearest = 1e30;
    for (size_t t = 0; t + 2 < simplified.indices.size(); t += 3) {
      nearest = std::min(nearest, point_triangle_distance(
                                      p, simplified.vertices[simplified.indices[t]].position_m,
                                      simplified.vertices[simplified.indices[t + 1]].position_m,
                                      simplified.vertices[simplified.indices[t + 2]].position_m));
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

// Edges used by one triangle only, as position pairs.
size_t border_edges(const Mesh& mesh) {
  std::map<std::pair<glm::vec3, glm::vec3>, int, decltype([](const auto& x, const auto& y) {
             auto key = [](const glm::vec3& v) { return std::tuple(v.x, v.y, v.z); };
             return std::tuple(key(x.first), key(x.second)) <
                    std::tuple(key(y.first), key(y.second));
           })>
      uses;
  auto ordered = [](glm::vec3 a, glm::vec3 b) {
    if (std::tuple(b.x, b.y, b.z) < std::tuple(a.x, a.y, a.z)) std::swap(a, b);
    return std::pair(a, b);
  };
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      ++uses[ordered(mesh.vertices[mesh.indices[t + k]].position_m,
                     mesh.vertices[mesh.indices[t + (k + 1) % 3]].position_m)];
    }
  }
  return size_t(
      std::count_if(uses.begin(), uses.end(), [](const auto& e) { return e.second == 1; }));
}

class Simplification : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!mesh_simplification_available()) GTEST_SKIP() << "built without meshoptimizer";
  }
};

TEST_F(Simplification, DenseSphereMeetsTheBudgetWithinTheBound) {
  const Mesh dense = mesh_of(test::uv_sphere(300, 400));  // 240 000 triangles
  const std::uint64_t budget = 4000;
  const double bound = 0.02;  // 2 % of the radius: loose enough for the budget to stop it
  const auto start = std::chrono::steady_clock::now();
  SimplifiedMesh simple = simplify_mesh(dense, budget, bound);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("%zu -> %zu triangles in %.1f ms (%.1f ms per 10^5), error %.5f\n",
              dense.indices.size() / 3, simple.mesh.indices.size() / 3, seconds * 1e3,
              seconds * 1e3 * 1e5 / double(dense.indices.size() / 3), simple.error);
  EXPECT_LE(simple.mesh.indices.size() / 3, budget);
  EXPECT_GT(simple.mesh.indices.size() / 3, budget / 2) << "the bound let it reach the budget";
  EXPECT_LE(max_deviation(dense, simple.mesh), bound);
  // A tight bound stops it before the budget: never coarser than the silhouette needs.
  const double tight_bound = 0.004;
  SimplifiedMesh tight = simplify_mesh(dense, 100, tight_bound);
  EXPECT_GT(tight.mesh.indices.size() / 3, budget);
  EXPECT_LE(max_deviation(dense, tight.mesh), tight_bound);
}

TEST_F(Simplification, OpenMeshKeepsItsBorder) {
  test::TestTriangles cap = test::uv_sphere(200, 200);
  cap.indices.resize(cap.indices.size() / 2);  // the upper half: an open bowl
  const Mesh bowl = mesh_of(cap);
  SimplifiedMesh simple = simplify_mesh(bowl, 500, 0.05);
  EXPECT_LT(simple.mesh.indices.size(), bowl.indices.size() / 4);
  EXPECT_EQ(border_edges(simple.mesh), border_edges(bowl)) << "the rim is locked";
  EXPECT_GT(border_edges(bowl), 0u);
}

TEST_F(Simplification, CasterIsCoarserAndWelded) {
  const Mesh dense = mesh_of(closed_sphere(150, 200));
  SimplifiedMesh caster = simplify_caster(dense, 800, 0.1);
  EXPECT_LE(caster.mesh.indices.size() / 3, 800u);
  EXPECT_EQ(border_edges(caster.mesh), 0u) << "welded: closed like the sphere";
  EXPECT_LE(max_deviation(dense, caster.mesh), 0.1);
  for (const Vertex& v : caster.mesh.vertices) {  // the sphere's own vertices, outward normals
    EXPECT_NEAR(glm::length(v.position_m), 1.0f, 1e-5f);
    EXPECT_GT(glm::dot(v.normal, v.position_m), 0.9f);
  }
}

TEST_F(Simplification, VertexOrderKeepsTheTriangles) {
  Mesh mesh = mesh_of(test::uv_sphere(40, 60));
  const size_t triangles = mesh.indices.size() / 3;
  optimize_vertex_order(mesh);
  EXPECT_EQ(mesh.indices.size() / 3, triangles);
  for (uint32_t i : mesh.indices) ASSERT_LT(i, mesh.vertices.size());
}

void expect_shared_model_fits(const std::string& path) {
  ModelLoadOptions options;
  options.cache_dir.clear();
  auto loaded = load_prepared_model(path, options);
  ASSERT_TRUE(loaded) << loaded.error();
  const Mesh& full = loaded.value().model.mesh;
  const float size = glm::distance(full.bounds_min(), full.bounds_max());
  const std::uint64_t budget = std::max<std::uint64_t>(64, full.indices.size() / 3 / 8);
  const double bound = 0.005 * size;
  SimplifiedMesh simple = simplify_mesh(full, budget, bound);
  const double deviation = max_deviation(full, simple.mesh);
  std::printf("%s: %zu -> %zu triangles, deviation %.4f (bound %.4f)\n", path.c_str(),
              full.indices.size() / 3, simple.mesh.indices.size() / 3, deviation, bound);
  EXPECT_LE(simple.mesh.indices.size() / 3, full.indices.size() / 3);
  EXPECT_LE(deviation, bound);
  EXPECT_EQ(border_edges(simple.mesh), border_edges(full));
}

TEST_F(Simplification, SpotWithinTheBound) {
  HATCHLIGHT_SHARED_MESH_OR_SKIP(spot, "spot.obj");
  expect_shared_model_fits(spot);
}

TEST_F(Simplification, FandiskWithinTheBound) {
  HATCHLIGHT_SHARED_MESH_OR_SKIP(fandisk, "fandisk.obj");
  expect_shared_model_fits(fandisk);
}

}  // namespace
}  // namespace hatchlight::scene
