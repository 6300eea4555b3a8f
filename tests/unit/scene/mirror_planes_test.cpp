// Mirror planes (scene/mirror_planes.h): the faces a shape reflects in, which of them the eye
// sees the front of, and the reflection about a plane.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/mirror_planes.h"

namespace hatchlight::scene {
namespace {

SceneObject mirror(std::vector<MirrorFace> faces, const glm::mat4& model, float reflect = 0.5f) {
  SceneObject object;
  object.reflect = reflect;
  object.mirror_faces = std::move(faces);
  object.model = model;
  return object;
}

TEST(MirrorPlanes, ReflectionMirrorsPointsAboutThePlane) {
  const glm::vec3 n = glm::normalize(glm::vec3(1.0f, 2.0f, -0.5f));
  const glm::vec4 plane(n, -1.5f);  // n·p = 1.5
  const glm::mat4 r = reflection_matrix(plane);
  const glm::vec3 p(0.3f, -2.0f, 4.0f);
  const glm::vec3 q(r * glm::vec4(p, 1.0f));
  EXPECT_NEAR(signed_distance_m(plane, q), -signed_distance_m(plane, p), 1e-5f);
  EXPECT_NEAR(glm::length(glm::cross(q - p, n)), 0.0f, 1e-5f);  // moved along the normal only
  EXPECT_NEAR(glm::determinant(r), -1.0f, 1e-5f);
  const glm::mat4 twice = r * r;
  for (int c = 0; c < 4; ++c) {
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(twice[c][k], c == k ? 1.0f : 0.0f, 1e-5f);
  }
  const glm::vec3 on_plane = 1.5f * n + glm::vec3(glm::cross(n, glm::vec3(0, 0, 1)));
  EXPECT_NEAR(glm::distance(glm::vec3(r * glm::vec4(on_plane, 1.0f)), on_plane), 0.0f, 1e-5f);
}

TEST(MirrorPlanes, AFloorIsSeenFromAboveOnly) {
  const SceneObject floor =
      mirror(plane_mirror_faces(4.0f, 2.0f), glm::translate(glm::mat4(1.0f), {0, 0.5f, 0}));
  const std::vector<MirrorPlane> above = object_mirror_planes(floor, 3, {0, 3, 5});
  ASSERT_EQ(above.size(), 1u);
  EXPECT_EQ(above[0].object_index, 3u);
  EXPECT_FLOAT_EQ(above[0].reflect, 0.5f);
  EXPECT_NEAR(glm::distance(glm::vec3(above[0].plane), glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(above[0].plane.w, -0.5f, 1e-6f);
  EXPECT_NEAR(above[0].corners_m[2].x, 2.0f, 1e-6f);
  EXPECT_NEAR(above[0].corners_m[2].z, 1.0f, 1e-6f);
  EXPECT_TRUE(object_mirror_planes(floor, 3, {0, -1, 5}).empty()) << "below";
  EXPECT_TRUE(object_mirror_planes(floor, 3, {0, 0.5f, 5}).empty()) << "in the plane";
  EXPECT_TRUE(
      object_mirror_planes(mirror(plane_mirror_faces(4, 2), glm::mat4(1.0f), 0.0f), 0, {0, 3, 5})
          .empty())
      << "reflect = 0 is no mirror";
}

TEST(MirrorPlanes, ABoxShowsTheFacesTowardsTheEye) {
  const SceneObject box =
      mirror(box_mirror_faces({1, 2, 3}), glm::scale(glm::mat4(1.0f), {2, 2, 2}));
  EXPECT_EQ(object_mirror_planes(box, 0, {0, 0, 10}).size(), 1u);
  EXPECT_EQ(object_mirror_planes(box, 0, {10, 0, 10}).size(), 2u);
  const std::vector<MirrorPlane> corner = object_mirror_planes(box, 0, {10, 10, 10});
  ASSERT_EQ(corner.size(), 3u);
  for (const MirrorPlane& plane : corner) {
    EXPECT_NEAR(glm::length(glm::vec3(plane.plane)), 1.0f, 1e-6f);
    for (const glm::vec3& c : plane.corners_m) {
      EXPECT_NEAR(signed_distance_m(plane.plane, c), 0.0f, 1e-5f);
    }
  }
  // The +x face of a 1 x 2 x 3 box scaled by 2 lies at x = 1.
  const std::vector<MirrorPlane> front = object_mirror_planes(box, 0, {10, 0, 0});
  ASSERT_EQ(front.size(), 1u);
  EXPECT_NEAR(front[0].plane.w, -1.0f, 1e-6f);
}

TEST(MirrorPlanes, EyeOfViewIsTheCameraPosition) {
  const glm::vec3 eye(1.0f, 2.0f, 3.0f);
  const glm::vec3 found = eye_of_view(glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0, 1, 0)));
  EXPECT_NEAR(glm::distance(found, eye), 0.0f, 1e-5f);
}

}  // namespace
}  // namespace hatchlight::scene
