// The light frustum holds every caster and reaches the farthest receiver, for point and
// directional lights, near and far; which lights need a cube map; a spot's frustum is its cone
// where that is narrower than the casters'; the cube's faces and depth range.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "shadows/light_frustum_fit.h"

namespace hatchlight::shadows {
namespace {

void expect_inside(const LightFrustum& frustum, const scene::Aabb& box, const char* what) {
  for (int corner = 0; corner < 8; ++corner) {
    glm::vec3 p((corner & 1) ? box.max_m.x : box.min_m.x, (corner & 2) ? box.max_m.y : box.min_m.y,
                (corner & 4) ? box.max_m.z : box.min_m.z);
    glm::vec4 clip = frustum.view_projection * glm::vec4(p, 1.0f);
    ASSERT_GT(clip.w, 0.0f) << what;
    glm::vec3 ndc = glm::vec3(clip) / clip.w;
    EXPECT_LE(std::abs(ndc.x), 1.0001f) << what << " corner " << corner;
    EXPECT_LE(std::abs(ndc.y), 1.0001f) << what << " corner " << corner;
    EXPECT_GE(ndc.z, -1.0001f) << what << " corner " << corner;
    EXPECT_LE(ndc.z, 1.0001f) << what << " corner " << corner;
  }
}

const scene::Aabb kKnot{{-1.4f, 1.0f, -1.4f}, {1.4f, 2.8f, 1.4f}};
const scene::Aabb kFloor{{-4.2f, 0.0f, -4.2f}, {4.2f, 0.0f, 4.2f}};

TEST(LightFrustumFit, PointLightHoldsCastersAndReachesReceivers) {
  for (float azimuth : {0.0f, 35.0f, 170.0f, 300.0f}) {
    for (float elevation : {15.0f, 60.0f, 89.0f}) {
      scene::LightPose light = scene::light_pose({}, azimuth, elevation, 7.0f);
      LightFrustum frustum = fit_light_frustum(light, kKnot, kFloor, 1024);
      EXPECT_TRUE(frustum.perspective);
      expect_inside(frustum, kKnot, "caster");
      // The far plane reaches every receiver corner.
      for (int corner = 0; corner < 8; ++corner) {
        glm::vec3 p((corner & 1) ? kFloor.max_m.x : kFloor.min_m.x, 0.0f,
                    (corner & 4) ? kFloor.max_m.z : kFloor.min_m.z);
        glm::vec4 view = frustum.view * glm::vec4(p, 1.0f);
        EXPECT_LE(-view.z, frustum.far_m) << "receiver beyond far plane";
      }
      EXPECT_GT(frustum.near_m, 0.0f);
      EXPECT_GT(frustum.texel_m_at_unit_distance, 0.0f);
    }
  }
}

TEST(LightFrustumFit, TightAroundDistantCasters) {
  // A caster of radius r at distance d spans a cone of half-angle asin(r/d).
  scene::LightPose light = scene::light_pose({}, 0.0f, 60.0f, 40.0f);
  LightFrustum frustum = fit_light_frustum(light, kKnot, kFloor, 1024);
  float radius = kKnot.radius_m();
  float distance = glm::length(kKnot.centre() - light.position_m);
  float expected_texel = 2.0f * std::tan(std::asin(radius / distance)) / 1024.0f;
  EXPECT_NEAR(frustum.texel_m_at_unit_distance, expected_texel, 1e-6f);
}

TEST(LightFrustumFit, LightInsideCasterBoundsGetsWidestCone) {
  scene::LightPose light;
  light.position_m = kKnot.centre();
  LightFrustum frustum = fit_light_frustum(light, kKnot, kFloor, 512);
  EXPECT_NEAR(frustum.texel_m_at_unit_distance, 2.0f * std::tan(glm::radians(60.0f)) / 512.0f,
              1e-6f);
  EXPECT_TRUE(std::isfinite(frustum.view_projection[0][0]));
}

TEST(LightFrustumFit, DirectionalLightHoldsCasters) {
  scene::LightPose light;
  light.type = scene::LightType::Directional;
  light.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  LightFrustum frustum = fit_light_frustum(light, kKnot, kFloor, 1024);
  EXPECT_FALSE(frustum.perspective);
  expect_inside(frustum, kKnot, "caster");
}

TEST(LightFrustumFit, StraightDownHasAValidUpVector) {
  scene::LightPose light;
  light.position_m = {0.0f, 8.0f, 0.0f};
  LightFrustum frustum = fit_light_frustum(light, kKnot, kFloor, 1024);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(frustum.view_projection[c][r]));
  }
  expect_inside(frustum, kKnot, "caster");
}

const scene::Aabb kCasters{glm::vec3(-1.0f), glm::vec3(1.0f)};  // radius √3 m
const scene::Aabb kReceivers{glm::vec3(-5.0f, -1.5f, -5.0f), glm::vec3(5.0f, -1.0f, 5.0f)};

scene::LightPose point_at(const glm::vec3& position,
                          scene::LightType type = scene::LightType::Point) {
  scene::LightPose light;
  light.type = type;
  light.position_m = position;
  light.direction = glm::normalize(-position);
  return light;
}

TEST(NeedsCubeMap, OnlyForAPointLightAmongOrNearItsCasters) {
  EXPECT_TRUE(needs_cube_map(point_at({0.0f, 0.5f, 0.0f}), kCasters));   // inside
  EXPECT_TRUE(needs_cube_map(point_at({0.0f, 1.9f, 0.0f}), kCasters));   // cone > 120°
  EXPECT_FALSE(needs_cube_map(point_at({0.0f, 6.0f, 0.0f}), kCasters));  // asin(√3/6) ≈ 17°
  EXPECT_FALSE(needs_cube_map(point_at({0.0f, 0.5f, 0.0f}, scene::LightType::Spot), kCasters));
  EXPECT_FALSE(
      needs_cube_map(point_at({0.0f, 0.5f, 0.0f}, scene::LightType::Directional), kCasters));
}

TEST(FitLightFrustum, SpotUsesItsConeWhereNarrowerThanTheCasters) {
  constexpr int kTexels = 1024;
  scene::LightPose spot = point_at({0.0f, 4.0f, 0.0f}, scene::LightType::Spot);
  spot.spot_half_angle_deg = 10.0f;  // the casters subtend asin(√3/4) ≈ 25.7°
  const LightFrustum narrow = fit_light_frustum(spot, kCasters, kReceivers, kTexels);
  EXPECT_NEAR(narrow.texel_m_at_unit_distance, 2.0f * std::tan(glm::radians(10.0f)) / kTexels,
              1e-7f);
  spot.spot_half_angle_deg = 50.0f;
  const LightFrustum wide = fit_light_frustum(spot, kCasters, kReceivers, kTexels);
  const float casters_half_angle = std::asin(std::sqrt(3.0f) / 4.0f);
  EXPECT_NEAR(wide.texel_m_at_unit_distance, 2.0f * std::tan(casters_half_angle) / kTexels, 1e-7f);
}

TEST(FitCubeFrustum, FacesLookDownTheAxesAndDepthBracketsTheScene) {
  const scene::LightPose light = point_at({0.2f, 0.3f, -0.1f});
  const CubeFrustum cube = fit_cube_frustum(light, kCasters, kReceivers, 512);
  EXPECT_GT(cube.near_m, 0.0f);
  EXPECT_LT(cube.near_m, 0.05f) << "the light is inside the casters' box";
  // The farthest receiver corner (5, -1.5, -5)... from the light is within far.
  EXPECT_GE(cube.far_m, glm::length(glm::vec3(-5.0f, -1.5f, 5.0f) - light.position_m));
  EXPECT_FLOAT_EQ(cube.texel_m_at_unit_distance, 2.0f / 512.0f);
  const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int face = 0; face < 6; ++face) {
    // A point 2 m down the face's axis lands at the face's centre, in front of the light.
    glm::vec4 clip = cube.face_view_projection[size_t(face)] *
                     glm::vec4(light.position_m + 2.0f * axes[face], 1.0f);
    EXPECT_NEAR(clip.x / clip.w, 0.0f, 1e-5f) << face;
    EXPECT_NEAR(clip.y / clip.w, 0.0f, 1e-5f) << face;
    EXPECT_GT(clip.w, 0.0f) << face;
  }
}

TEST(ReceiversInView, AClosePerCameraSeesPartOfALargeFloor) {
  const scene::Aabb floor{{-20.0f, 0.0f, -20.0f}, {20.0f, 0.0f, 20.0f}};
  // Looking straight down at (5, 0, 5) from 3 m with a 40° field of view: about 2.2 m across.
  const glm::mat4 view_projection =
      glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 4.0f) *
      glm::lookAt(glm::vec3(5.0f, 3.0f, 5.0f), glm::vec3(5.0f, 0.0f, 5.0f),
                  glm::vec3(0.0f, 0.0f, -1.0f));
  const scene::Aabb visible = receivers_in_view(floor, view_projection);
  EXPECT_NEAR(visible.centre().x, 5.0f, 0.01f);
  EXPECT_NEAR(visible.centre().z, 5.0f, 0.01f);
  EXPECT_LT(visible.max_m.x - visible.min_m.x, 3.0f);  // the far plane's 2.9 m at 4 m
  EXPECT_GT(visible.max_m.x - visible.min_m.x, 2.0f);
  // Looking away: nothing of the floor in view keeps the whole floor.
  const glm::mat4 looking_up =
      glm::perspective(glm::radians(40.0f), 1.0f, 0.5f, 4.0f) *
      glm::lookAt(glm::vec3(0.0f, 10.0f, 0.0f), glm::vec3(0.0f, 20.0f, 0.0f),
                  glm::vec3(0.0f, 0.0f, -1.0f));
  const scene::Aabb none = receivers_in_view(floor, looking_up);
  EXPECT_EQ(none.min_m, floor.min_m);
  EXPECT_EQ(none.max_m, floor.max_m);
}

TEST(FitLightFrustum, ACloseUpGetsFinerTexelsAndStillHoldsWhatIsSeen) {
  const scene::Aabb casters{{-1.0f, 0.5f, -1.0f}, {1.0f, 2.0f, 1.0f}};
  const scene::Aabb floor{{-20.0f, 0.0f, -20.0f}, {20.0f, 0.0f, 20.0f}};
  const scene::Aabb seen{{0.2f, 0.0f, 0.2f}, {1.2f, 0.0f, 1.2f}};  // a 1 m patch near the casters
  const scene::LightPose light = point_at({0.0f, 8.0f, 0.0f});
  const LightFrustum whole = fit_light_frustum(light, casters, floor, 1024);
  const LightFrustum close_up = fit_light_frustum(light, casters, seen, 1024);
  EXPECT_LT(close_up.texel_m_at_unit_distance, 0.6f * whole.texel_m_at_unit_distance);
  expect_inside(close_up, seen, "receiver in view");
}

TEST(FitLightFrustum, DirectionalCloseUpGetsFinerTexelsAndStillHoldsWhatIsSeen) {
  const scene::Aabb casters{{-1.0f, 0.5f, -1.0f}, {1.0f, 2.0f, 1.0f}};
  const scene::Aabb floor{{-20.0f, 0.0f, -20.0f}, {20.0f, 0.0f, 20.0f}};
  const scene::Aabb seen{{0.2f, 0.0f, 0.2f}, {1.2f, 0.0f, 1.2f}};
  scene::LightPose sun;
  sun.type = scene::LightType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  const LightFrustum whole = fit_light_frustum(sun, casters, floor, 1024);
  const LightFrustum close_up = fit_light_frustum(sun, casters, seen, 1024);
  EXPECT_LT(close_up.texel_m_at_unit_distance, 0.6f * whole.texel_m_at_unit_distance);
  expect_inside(close_up, seen, "receiver in view");
  // Casters between the sun and what is seen are inside the box's depth range.
  glm::vec4 above =
      close_up.view_projection * glm::vec4(0.7f - 0.3f * 1.5f, 1.5f, 0.7f - 0.2f * 1.5f, 1.0f);
  EXPECT_GE(above.z / above.w, -1.0f);
}

}  // namespace
}  // namespace hatchlight::shadows
