// Pixel → direction: known rays of a pinhole camera, and agreement with the inverse.
#include <gtest/gtest.h>

#include <cmath>

#include "camera/camera_geometry.h"

namespace hatchlight::camera {
namespace {

constexpr CameraIntrinsics kIntrinsics{500.0, 500.0, 320.0, 240.0};

TEST(CameraGeometry, PrincipalPointLooksAlongThePose) {
  const CameraGeometry geometry(kIntrinsics, {.yaw_deg = 30.0, .pitch_deg = 40.0, .roll_deg = 0.0});
  const LightDirection d = geometry.direction_of({320.0, 240.0});
  EXPECT_NEAR(d.azimuth_deg, 30.0, 1e-9);
  EXPECT_NEAR(d.elevation_deg, 40.0, 1e-9);
}

TEST(CameraGeometry, OneFocalLengthOffAxisIsFortyFiveDegrees) {
  const CameraGeometry geometry(kIntrinsics, {});
  // Up in the image (smaller row) is up in the scene.
  const LightDirection up = geometry.direction_of({320.0, 240.0 - 500.0});
  EXPECT_NEAR(up.elevation_deg, 45.0, 1e-9);
  EXPECT_NEAR(angle_between_deg(up, {0.0, 0.0}), 45.0, 1e-9);
  // Left and right are 45° either side of the axis, at azimuths 315 and 45 (or the mirror).
  const LightDirection right = geometry.direction_of({320.0 + 500.0, 240.0});
  const LightDirection left = geometry.direction_of({320.0 - 500.0, 240.0});
  EXPECT_NEAR(right.elevation_deg, 0.0, 1e-9);
  EXPECT_NEAR(angle_between_deg(right, left), 90.0, 1e-9);
  EXPECT_NEAR(std::fmod(right.azimuth_deg + left.azimuth_deg, 360.0), 0.0, 1e-9);
}

TEST(CameraGeometry, RollTurnsTheImage) {
  const CameraGeometry level(kIntrinsics, {});
  const CameraGeometry rolled(kIntrinsics, {.yaw_deg = 0.0, .pitch_deg = 0.0, .roll_deg = 90.0});
  // Rolled a quarter turn, what was 100 px up the image is 100 px to one side.
  const LightDirection above = level.direction_of({320.0, 140.0});
  const LightDirection beside_a = rolled.direction_of({420.0, 240.0});
  const LightDirection beside_b = rolled.direction_of({220.0, 240.0});
  EXPECT_LT(std::min(angle_between_deg(above, beside_a), angle_between_deg(above, beside_b)), 1e-9);
}

TEST(CameraGeometry, PixelOfInvertsDirectionOf) {
  const CameraGeometry geometry({620.0, 600.0, 330.5, 250.25},
                                {.yaw_deg = 200.0, .pitch_deg = 25.0, .roll_deg = 7.0});
  for (double x = 0.0; x <= 640.0; x += 80.0) {
    for (double y = 0.0; y <= 480.0; y += 60.0) {
      const std::optional<PixelPoint> back = geometry.pixel_of(geometry.direction_of({x, y}));
      ASSERT_TRUE(back);
      EXPECT_NEAR(back->x_px, x, 1e-6);
      EXPECT_NEAR(back->y_px, y, 1e-6);
    }
  }
  EXPECT_FALSE(geometry.pixel_of({20.0, -25.0}));  // directly behind the camera
}

}  // namespace
}  // namespace hatchlight::camera
