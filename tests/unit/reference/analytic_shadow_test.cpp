// Shadows whose shape is known in closed form: a sphere's umbra on a plane under a point light
// (similar triangles), and the penumbra of a straight occluder edge under a disc light (the
// visible fraction is a circular segment of the disc).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "reference/light_visibility.h"

namespace hatchlight::reference {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;
constexpr float kRayOffsetM = 1e-5f;
const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

std::vector<Triangle> uv_sphere(const glm::vec3& centre_m, float radius_m, int segments_around,
                                int rings) {
  const auto point = [&](int ring, int segment) {
    const float polar = kPi * float(ring) / float(rings);
    const float azimuth = 2.0f * kPi * float(segment) / float(segments_around);
    return centre_m + radius_m * glm::vec3(std::sin(polar) * std::cos(azimuth), std::cos(polar),
                                           std::sin(polar) * std::sin(azimuth));
  };
  std::vector<Triangle> triangles;
  for (int ring = 0; ring < rings; ++ring) {
    for (int segment = 0; segment < segments_around; ++segment) {
      const glm::vec3 a = point(ring, segment), b = point(ring + 1, segment),
                      c = point(ring + 1, segment + 1), d = point(ring, segment + 1);
      triangles.push_back({a, b, c});  // zero-area at the poles: must be harmless
      triangles.push_back({a, c, d});
    }
  }
  return triangles;
}

ReferenceLight point_light_above(float height_m, float radius_m) {
  ReferenceLight light;
  light.pose.type = scene::LightType::Point;
  light.pose.position_m = glm::vec3(0.0f, height_m, 0.0f);
  light.pose.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  light.radius_m = radius_m;
  light.distance_m = height_m;
  return light;
}

TEST(AnalyticShadow, SphereUmbraRadiusOnPlaneBySimilarTriangles) {
  const float sphere_radius_m = 0.5f, sphere_height_m = 1.5f, light_height_m = 4.0f;
  const LightVisibility shadows(uv_sphere({0.0f, sphere_height_m, 0.0f}, sphere_radius_m, 256, 128),
                                kRayOffsetM);
  const ReferenceLight light = point_light_above(light_height_m, 0.0f);
  // The shadow cone touches the sphere: sin(half angle) = r / (L − h).
  const float to_centre_m = light_height_m - sphere_height_m;
  const float umbra_radius_m =
      light_height_m * sphere_radius_m /
      std::sqrt(to_centre_m * to_centre_m - sphere_radius_m * sphere_radius_m);
  for (float azimuth_deg : {0.0f, 37.0f, 90.0f, 200.0f}) {
    const glm::vec3 along(std::cos(glm::radians(azimuth_deg)), 0.0f,
                          std::sin(glm::radians(azimuth_deg)));
    for (float fraction = 0.0f; fraction <= 2.0f; fraction += 0.01f) {
      // The tessellated sphere is inscribed: allow its 0.01 % shrink and 0.5 % either side.
      if (std::abs(fraction - 1.0f) < 0.005f) continue;
      const float visibility =
          shadows.visibility(fraction * umbra_radius_m * along, kUp, light, LightSampling{}, 0);
      EXPECT_EQ(visibility, fraction < 1.0f ? 0.0f : 1.0f)
          << "at " << fraction << " of the umbra radius, azimuth " << azimuth_deg;
    }
  }
}

// The fraction of the unit disc with x > u.
float disc_fraction_beyond(float u) {
  u = std::clamp(u, -1.0f, 1.0f);
  return (std::acos(u) - u * std::sqrt(1.0f - u * u)) / kPi;
}

TEST(AnalyticShadow, DiscLightPenumbraOfStraightEdge) {
  // A large plate over x < 0 at occluder height; the receiver is the plane y = 0; the light
  // is a horizontal disc of radius R facing down.
  const float light_height_m = 5.0f, occluder_height_m = 2.0f, light_radius_m = 0.4f;
  const float plate_m = 50.0f;
  const std::vector<Triangle> plate{{{-plate_m, occluder_height_m, -plate_m},
                                     {0.0f, occluder_height_m, -plate_m},
                                     {0.0f, occluder_height_m, plate_m}},
                                    {{-plate_m, occluder_height_m, -plate_m},
                                     {0.0f, occluder_height_m, plate_m},
                                     {-plate_m, occluder_height_m, plate_m}}};
  const LightVisibility shadows(plate, kRayOffsetM);
  const ReferenceLight light = point_light_above(light_height_m, light_radius_m);
  const LightSampling area{LightMode::Area, 32};

  // Distances from the light: d_o to the occluder edge, d_r to the receiver. The penumbra
  // spans 2R·(d_r − d_o)/d_o on the receiver (R the disc's radius), centred under the edge's
  // projection from the light centre (x = 0 here).
  const float d_occluder_m = light_height_m - occluder_height_m, d_receiver_m = light_height_m;
  const float penumbra_width_m =
      2.0f * light_radius_m * (d_receiver_m - d_occluder_m) / d_occluder_m;
  // 32×32 stratified samples along a straight edge: about 45 strata are cut, so the standard
  // error is under 0.004; allow five of them.
  const float tolerance = 0.02f;
  float squared_error_sum = 0.0f;
  int samples = 0;
  for (float x_m = -penumbra_width_m; x_m <= penumbra_width_m; x_m += penumbra_width_m / 50.0f) {
    // Where the line from this receiver point over the edge meets the light's plane.
    const float light_x_m = -x_m * d_occluder_m / (d_receiver_m - d_occluder_m);
    const float expected = disc_fraction_beyond(light_x_m / light_radius_m);
    const float actual =
        shadows.visibility({x_m, 0.0f, 0.3f}, kUp, light, area, uint64_t(samples) * 7919u);
    EXPECT_NEAR(actual, expected, tolerance) << "x = " << x_m << " m";
    if (std::abs(x_m) > 0.5f * penumbra_width_m + 1e-4f) {
      EXPECT_EQ(actual, x_m < 0.0f ? 0.0f : 1.0f) << "outside the penumbra at x = " << x_m;
    }
    squared_error_sum += (actual - expected) * (actual - expected);
    ++samples;
  }
  EXPECT_LT(std::sqrt(squared_error_sum / float(samples)), 0.006f);
}

TEST(AnalyticShadow, ZeroRadiusAreaLightEqualsHard) {
  const LightVisibility shadows(uv_sphere({0.0f, 1.5f, 0.0f}, 0.5f, 64, 32), kRayOffsetM);
  const ReferenceLight light = point_light_above(4.0f, 0.0f);
  for (float x_m = -2.0f; x_m <= 2.0f; x_m += 0.01f) {
    const glm::vec3 point(x_m, 0.0f, 0.1f);
    EXPECT_EQ(shadows.visibility(point, kUp, light, {LightMode::Area, 32}, 5),
              shadows.visibility(point, kUp, light, {LightMode::Hard, 1}, 5));
  }
}

TEST(AnalyticShadow, DirectionalLightIsParallel) {
  // Straight down: the sphere's shadow is a disc of the sphere's radius.
  const LightVisibility shadows(uv_sphere({0.0f, 1.5f, 0.0f}, 0.5f, 256, 128), kRayOffsetM);
  ReferenceLight light;
  light.pose.type = scene::LightType::Directional;
  light.pose.direction = -kUp;
  for (float x_m = 0.0f; x_m <= 1.0f; x_m += 0.01f) {
    if (std::abs(x_m - 0.5f) < 0.003f) continue;
    EXPECT_EQ(shadows.visibility({x_m, 0.0f, 0.0f}, kUp, light, {}, 0), x_m < 0.5f ? 0.0f : 1.0f)
        << "x = " << x_m;
  }
}

}  // namespace
}  // namespace hatchlight::reference
