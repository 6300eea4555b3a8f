// Zero-area and duplicated triangles, in the BVH and in a whole scene's reference: never a
// NaN or Inf, never a value outside {−1} ∪ [0, 1].
#include <gtest/gtest.h>

#include <cmath>

#include "reference/bvh.h"
#include "reference/visibility_image.h"

namespace hatchlight::reference {
namespace {

scene::Mesh mesh_of(const std::vector<Triangle>& triangles) {
  scene::Mesh mesh;
  for (const Triangle& t : triangles) {
    for (const glm::vec3& p : {t.a, t.b, t.c}) {
      mesh.indices.push_back(uint32_t(mesh.vertices.size()));
      mesh.vertices.push_back({p, glm::vec3(0.0f, 1.0f, 0.0f), glm::vec2(0.0f)});
    }
  }
  return mesh;
}

// A floor quad, and above it an occluder made of a quad, the same quad again, a triangle with a
// repeated vertex, a collinear one, and one collapsed to a point.
std::vector<Triangle> awkward_occluder() {
  const glm::vec3 a(-0.5f, 1.0f, -0.5f), b(0.5f, 1.0f, -0.5f), c(0.5f, 1.0f, 0.5f),
      d(-0.5f, 1.0f, 0.5f);
  return {{a, b, c}, {a, c, d}, {a, b, c}, {a, c, d}, {a, a, c}, {a, 0.5f * (a + c), c}, {b, b, b}};
}

TEST(DegenerateTriangles, BvhQueriesStayFinite) {
  std::vector<Triangle> triangles = awkward_occluder();
  for (int i = 0; i < 40; ++i) triangles.push_back(triangles[i % 7]);  // many duplicates
  const Bvh bvh(triangles);
  for (float x = -1.0f; x <= 1.0f; x += 0.05f) {
    Ray ray{glm::vec3(x, 3.0f, 0.0f), glm::vec3(0.0f, -1.0f, 0.0f)};
    const Hit hit = bvh.closest_hit(ray);
    EXPECT_EQ(bool(hit), std::abs(x) <= 0.5f) << "x = " << x;
    if (hit) {
      EXPECT_FLOAT_EQ(hit.t, 2.0f);
      EXPECT_TRUE(std::isfinite(hit.barycentric.x) && std::isfinite(hit.barycentric.y) &&
                  std::isfinite(hit.barycentric.z));
    }
  }
  // Straight along the collinear and point triangles' line: nothing to hit, nothing NaN.
  Ray along{glm::vec3(-2.0f, 1.0f, -2.0f), glm::vec3(1.0f, 0.0f, 1.0f)};
  const Hit edge_on = bvh.closest_hit(along);
  EXPECT_FALSE(edge_on);
}

TEST(DegenerateTriangles, SceneReferenceIsFiniteAndInRange) {
  scene::Scene scene;
  scene.camera.eye_m = glm::vec3(0.0f, 4.0f, 4.0f);
  const glm::vec3 p(-3.0f, 0.0f, -3.0f), q(3.0f, 0.0f, -3.0f), r(3.0f, 0.0f, 3.0f),
      s(-3.0f, 0.0f, 3.0f);
  std::vector<Triangle> floor{{p, r, q}, {p, s, r}, {p, r, q}, {p, p, r}};
  scene.objects.push_back({"floor", mesh_of(floor), glm::mat4(1.0f), false, true});
  scene.objects.push_back({"occluder", mesh_of(awkward_occluder()), glm::mat4(1.0f), true, true});
  CameraView camera;
  camera.width_px = 96;
  camera.height_px = 64;
  camera.view = scene.camera.view();
  camera.projection = scene.camera.projection(1.5f);
  ReferenceLight light;
  light.pose.position_m = glm::vec3(0.3f, 4.0f, 0.2f);
  light.pose.direction = glm::normalize(-light.pose.position_m);
  light.radius_m = 0.3f;
  for (LightMode mode : {LightMode::Hard, LightMode::Area}) {
    const std::vector<float> values = render_visibility(scene, camera, light, {mode, 4});
    int shadowed = 0;
    for (float v : values) {
      ASSERT_TRUE(std::isfinite(v));
      ASSERT_TRUE(v == kBackgroundVisibility || (v >= 0.0f && v <= 1.0f)) << v;
      if (v == 0.0f) ++shadowed;
    }
    EXPECT_GT(shadowed, 0);
  }
}

}  // namespace
}  // namespace hatchlight::reference
