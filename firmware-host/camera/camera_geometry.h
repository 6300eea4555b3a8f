#pragma once
// Pixel → light direction through a pinhole camera. The camera's pose is its orientation in
// the scene (yaw, pitch, roll of its optical axis, degrees); its position is taken to be the
// scene's centre, so a flashlight seen at a pixel lights the scene from that pixel's ray. (A
// visitor stands metres away from a table-sized exhibit, so the parallax this ignores is a few
// degrees at most.) Directions use the renderer's convention (render/scene/scene.cpp): y up,
// towards-light = (cos el · sin az, sin el, cos el · cos az). Pure.
#include <optional>

namespace hatchlight::camera {

struct CameraIntrinsics {
  double fx_px = 500.0;  // focal length in pixels, horizontal and vertical
  double fy_px = 500.0;
  double cx_px = 320.0;  // principal point, pixels from the top-left corner
  double cy_px = 240.0;
};

struct CameraPose {
  double yaw_deg = 0.0;    // azimuth of the optical axis (renderer convention)
  double pitch_deg = 0.0;  // elevation of the optical axis; |pitch| < 90
  double roll_deg = 0.0;   // rotation of the image about the axis, clockwise as seen by the camera
};

struct PixelPoint {
  double x_px = 0.0;  // column, 0 = left edge of the first pixel
  double y_px = 0.0;  // row, 0 = top edge of the first row
};

struct LightDirection {
  double azimuth_deg = 0.0;    // [0, 360)
  double elevation_deg = 0.0;  // [-90, 90]
};

class CameraGeometry {
 public:
  CameraGeometry(CameraIntrinsics intrinsics, CameraPose pose);

  LightDirection direction_of(PixelPoint pixel) const;
  // Where `direction` appears in the image; nullopt when it is behind the camera.
  std::optional<PixelPoint> pixel_of(LightDirection direction) const;

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  const CameraPose& pose() const { return pose_; }

 private:
  CameraIntrinsics intrinsics_;
  CameraPose pose_;
  // Camera axes in scene coordinates: image right, image down, optical axis.
  double right_[3];
  double down_[3];
  double forward_[3];
};

// Angle between two directions, degrees.
double angle_between_deg(LightDirection a, LightDirection b);

}  // namespace hatchlight::camera
