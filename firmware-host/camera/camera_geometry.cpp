#include "camera/camera_geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hatchlight::camera {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

double radians(double deg) { return deg / kDegPerRad; }

void unit_vector(LightDirection direction, double out[3]) {
  const double az = radians(direction.azimuth_deg);
  const double el = radians(direction.elevation_deg);
  out[0] = std::cos(el) * std::sin(az);
  out[1] = std::sin(el);
  out[2] = std::cos(el) * std::cos(az);
}

LightDirection direction_of_vector(const double v[3]) {
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const double elevation = std::asin(std::clamp(v[1] / length, -1.0, 1.0)) * kDegPerRad;
  double azimuth = std::atan2(v[0], v[2]) * kDegPerRad;
  if (azimuth < 0.0) azimuth += 360.0;
  if (azimuth >= 360.0) azimuth -= 360.0;
  return {azimuth, elevation};
}

double dot(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

CameraGeometry::CameraGeometry(CameraIntrinsics intrinsics, CameraPose pose)
    : intrinsics_(intrinsics), pose_(pose) {
  unit_vector({pose.yaw_deg, pose.pitch_deg}, forward_);
  // Image right is horizontal (before roll): forward × up, normalised. |pitch| < 90 keeps it
  // defined; the config reader enforces that.
  const double yaw = radians(pose.yaw_deg);
  const double level_right[3] = {-std::cos(yaw), 0.0, std::sin(yaw)};
  // Image down = forward × right (right-handed camera frame x right, y down, z forward).
  const double level_down[3] = {forward_[1] * level_right[2] - forward_[2] * level_right[1],
                                forward_[2] * level_right[0] - forward_[0] * level_right[2],
                                forward_[0] * level_right[1] - forward_[1] * level_right[0]};
  const double roll = radians(pose.roll_deg);
  for (int i = 0; i < 3; ++i) {
    right_[i] = std::cos(roll) * level_right[i] + std::sin(roll) * level_down[i];
    down_[i] = -std::sin(roll) * level_right[i] + std::cos(roll) * level_down[i];
  }
}

LightDirection CameraGeometry::direction_of(PixelPoint pixel) const {
  const double x = (pixel.x_px - intrinsics_.cx_px) / intrinsics_.fx_px;
  const double y = (pixel.y_px - intrinsics_.cy_px) / intrinsics_.fy_px;
  double ray[3];
  for (int i = 0; i < 3; ++i) ray[i] = x * right_[i] + y * down_[i] + forward_[i];
  return direction_of_vector(ray);
}

std::optional<PixelPoint> CameraGeometry::pixel_of(LightDirection direction) const {
  double v[3];
  unit_vector(direction, v);
  const double z = dot(v, forward_);
  if (z <= 1e-9) return std::nullopt;
  return PixelPoint{intrinsics_.cx_px + intrinsics_.fx_px * dot(v, right_) / z,
                    intrinsics_.cy_px + intrinsics_.fy_px * dot(v, down_) / z};
}

double angle_between_deg(LightDirection a, LightDirection b) {
  double u[3];
  double v[3];
  unit_vector(a, u);
  unit_vector(b, v);
  // atan2 of |u×v| and u·v stays accurate for small angles, where acos does not.
  const double cross[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                           u[0] * v[1] - u[1] * v[0]};
  return std::atan2(std::sqrt(dot(cross, cross)), dot(u, v)) * kDegPerRad;
}

}  // namespace hatchlight::camera
