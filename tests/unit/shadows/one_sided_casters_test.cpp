// Which casters' light depth may be drawn one-sided: closed meshes wound outwards, placed
// without mirroring, seen from a light outside their bounds; everything else two-sided.
#include <gtest/gtest.h>

#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/procedural.h"
#include "shadows/one_sided_casters.h"

namespace hatchlight::shadows {
namespace {

constexpr float kTestWeldToleranceM = 1e-5f;

EdgeAdjacency adjacency_of(const scene::Mesh& mesh) {
  return EdgeAdjacency(mesh.positions(), mesh.indices, kTestWeldToleranceM);
}

scene::Mesh reversed(scene::Mesh mesh) {
  for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
  }
  return mesh;
}

TEST(OneSidedCasters, ClosedMeshesWoundOutwardQualify) {
  EXPECT_TRUE(closed_and_wound_outward(adjacency_of(scene::make_sphere({.radius_m = 0.5f}))));
  EXPECT_TRUE(closed_and_wound_outward(
      adjacency_of(scene::make_trefoil_knot({.segments_along = 64, .segments_around = 8}))));
}

TEST(OneSidedCasters, InsideOutAndOpenMeshesDoNot) {
  EXPECT_FALSE(
      closed_and_wound_outward(adjacency_of(reversed(scene::make_sphere({.radius_m = 0.5f})))));
  EXPECT_FALSE(closed_and_wound_outward(adjacency_of(scene::make_plane({.divisions = 2}))));
  EXPECT_FALSE(closed_and_wound_outward(adjacency_of(scene::make_disc({.rings = 2}))));
}

// Two shells in one mesh: `outer` as it is, and `inner` moved by `offset_m`.
scene::Mesh two_shells(scene::Mesh outer, const scene::Mesh& inner, const glm::vec3& offset_m) {
  const auto base = uint32_t(outer.vertices.size());
  for (scene::Vertex vertex : inner.vertices) {
    vertex.position_m += offset_m;
    outer.vertices.push_back(vertex);
  }
  for (uint32_t index : inner.indices) outer.indices.push_back(base + index);
  return outer;
}

TEST(OneSidedCasters, EveryShellMustBeWoundOutward) {
  const scene::Mesh big = scene::make_sphere({.radius_m = 1.0f});
  const scene::Mesh small = scene::make_sphere({.radius_m = 0.3f});
  const glm::vec3 apart_m(3.0f, 0.0f, 0.0f);
  EXPECT_TRUE(closed_and_wound_outward(adjacency_of(two_shells(big, small, apart_m))));
  // The total signed volume is still positive, but the small shell faces inwards: its far
  // side would be the nearest depth the light sees of it.
  EXPECT_FALSE(closed_and_wound_outward(adjacency_of(two_shells(big, reversed(small), apart_m))));
}

scene::SceneObject object_of(scene::Mesh mesh, const glm::mat4& model, bool casts) {
  scene::SceneObject object;
  object.mesh = std::move(mesh);
  object.model = model;
  object.casts_shadow = casts;
  return object;
}

TEST(OneSidedCasters, ByObjectFromTheScene) {
  scene::Scene scene;
  const glm::mat4 lifted = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 2.0f, 0.0f));
  scene.objects.push_back(object_of(scene::make_sphere({.radius_m = 0.5f}), lifted, true));
  scene.objects.push_back(object_of(scene::make_plane({}), glm::mat4(1.0f), false));
  // Mirrored by its placement: inside out in the world.
  scene.objects.push_back(object_of(scene::make_sphere({.radius_m = 0.5f}),
                                    glm::scale(lifted, glm::vec3(-1.0f, 1.0f, 1.0f)), true));
  const std::vector<OneSidedCaster> casters = one_sided_casters(scene);
  ASSERT_EQ(casters.size(), 3u);
  EXPECT_TRUE(casters[0].closed_outward);
  EXPECT_NEAR(casters[0].centre_m.y, 2.0f, 1e-4f);
  EXPECT_GE(casters[0].radius_m, 0.5f);
  EXPECT_FALSE(casters[1].closed_outward);
  EXPECT_FALSE(casters[2].closed_outward);
}

LightFrustum perspective_from(const glm::vec3& eye_m) {
  LightFrustum frustum;
  frustum.perspective = true;
  frustum.view = glm::lookAt(eye_m, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
  return frustum;
}

TEST(OneSidedCasters, OnlyWhileTheLightIsOutsideTheCastersBounds) {
  const OneSidedCaster caster{true, glm::vec3(0.0f), 1.0f};
  EXPECT_TRUE(may_cull_back_faces(caster, perspective_from(glm::vec3(0.0f, 3.0f, 0.0f))));
  EXPECT_FALSE(may_cull_back_faces(caster, perspective_from(glm::vec3(0.0f, 0.5f, 0.0f))));
  LightFrustum orthographic = perspective_from(glm::vec3(0.0f, 0.5f, 0.0f));
  orthographic.perspective = false;  // a directional light: its eye is behind every caster
  EXPECT_TRUE(may_cull_back_faces(caster, orthographic));
  const OneSidedCaster open{false, glm::vec3(0.0f), 1.0f};
  EXPECT_FALSE(may_cull_back_faces(open, perspective_from(glm::vec3(0.0f, 3.0f, 0.0f))));
}

}  // namespace
}  // namespace hatchlight::shadows
