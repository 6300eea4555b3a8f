// Billboard bases: an axis billboard stays upright and faces the camera round its axis; a
// screen billboard lies in the image plane; looking straight down the axis gives a finite,
// orthonormal, edge-on quad (no normalised zero vector), and so does looking almost down it.
#include <gtest/gtest.h>

#include "scene/billboard.h"
#include "scene/scene.h"

namespace hatchlight::scene {
namespace {

void expect_orthonormal(const BillboardBasis& b) {
  for (const glm::vec3& v : {b.right, b.up, b.normal}) {
    ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z));
    EXPECT_NEAR(glm::length(v), 1.0f, 1e-5f);
  }
  EXPECT_NEAR(glm::dot(b.right, b.up), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(b.right, b.normal), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(b.up, b.normal), 0.0f, 1e-5f);
}

Camera camera_at(glm::vec3 eye, glm::vec3 target, glm::vec3 up = {0, 1, 0}) {
  Camera camera;
  camera.eye_m = eye;
  camera.target_m = target;
  camera.up = up;
  return camera;
}

TEST(Billboard, AxisBillboardIsUprightAndFacesTheCamera) {
  const Camera camera = camera_at({3, 2, 4}, {0, 1, 0});
  const BillboardBasis b = billboard_basis({}, camera, {0, 0, 0});
  expect_orthonormal(b);
  EXPECT_NEAR(glm::distance(b.up, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  const glm::vec3 to_eye = glm::normalize(glm::vec3(3, 0, 4));
  EXPECT_NEAR(glm::dot(b.normal, to_eye), 1.0f, 1e-5f);
}

TEST(Billboard, ScreenBillboardLiesInTheImagePlane) {
  BillboardParams params;
  params.facing = BillboardFacing::Screen;
  const Camera camera = camera_at({3, 5, 4}, {0, 1, 0});
  const BillboardBasis b = billboard_basis(params, camera, {1, 0, 0});
  expect_orthonormal(b);
  EXPECT_NEAR(glm::dot(b.normal, glm::normalize(camera.eye_m - camera.target_m)), 1.0f, 1e-5f);
}

TEST(Billboard, LookingDownTheAxisIsFiniteAndEdgeOn) {
  const Camera above = camera_at({0, 9, 0}, {0, 0, 0}, {0, 0, -1});
  const BillboardBasis exact = billboard_basis({}, above, {0, 0, 0});
  expect_orthonormal(exact);
  EXPECT_NEAR(std::abs(glm::dot(exact.normal, glm::vec3(0, 1, 0))), 0.0f, 1e-6f) << "edge-on";
  // A hair off the axis: still finite and orthonormal, whichever branch it takes.
  const BillboardBasis near =
      billboard_basis({}, camera_at({1e-6f, 9, 0}, {0, 0, 0}, {0, 0, -1}), {0, 0, 0});
  expect_orthonormal(near);
  const Mesh quad = make_billboard({}, exact);
  for (const Vertex& v : quad.vertices) {
    EXPECT_TRUE(std::isfinite(v.position_m.x) && std::isfinite(v.position_m.y) &&
                std::isfinite(v.position_m.z));
  }
}

TEST(Billboard, EyeOnTheFootIsFinite) {
  // No direction from the foot to the eye, and the axis along the camera's screen up.
  expect_orthonormal(billboard_basis({}, camera_at({0, 0, 0}, {0, 0, -1}), {0, 0, 0}));
}

TEST(Billboard, QuadSpansItsSizeFromTheFoot) {
  BillboardParams params;
  params.width_m = 2.0f;
  params.height_m = 3.0f;
  const Mesh quad =
      make_billboard(params, billboard_basis(params, camera_at({0, 1, 5}, {0, 1, 0}), {}));
  EXPECT_NEAR(quad.bounds_min().y, 0.0f, 1e-6f);
  EXPECT_NEAR(quad.bounds_max().y, 3.0f, 1e-6f);
  EXPECT_NEAR(quad.bounds_max().x - quad.bounds_min().x, 2.0f, 1e-6f);
  // The hatch uv of the top-right corner is the sprite's (1, 1) scaled.
  EXPECT_EQ(quad.vertices[3].hatch_uv, sprite_hatch_per_uv(params));
}

}  // namespace
}  // namespace hatchlight::scene
