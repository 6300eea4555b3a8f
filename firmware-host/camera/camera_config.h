#pragma once
// The [camera] table of inputd.toml: which frame source, the camera's intrinsics and pose,
// the tracker's settings and the inputs its light direction drives. Pure: text in, plain
// values or an error naming file, line and dotted key (`inputd.toml:40: camera.pose.pitch: …`).
//
//   [camera]
//   enabled = false                 # the default: no camera
//   source = "libcamera"            # libcamera | file | synthetic
//   camera_id = ""                  # libcamera: empty = first camera
//   path = "clips/visitor.mp4"      # file: a video, or an image sequence "dir/frame-%04d.png"
//   loop = true                     # file: start again at the end
//   width = 640  height = 480       # libcamera and synthetic frame size
//   frames_per_s = 30.0             # file and synthetic pacing
//   intrinsics = { fx = 500.0, fy = 500.0, cx = 320.0, cy = 240.0 }   # pixels
//   pose = { yaw = 0.0, pitch = 35.0, roll = 0.0 }                     # degrees
//   azimuth_input = "flashlight_azimuth"     # Position events, millidegrees [0, 360000)
//   elevation_input = "flashlight_elevation" # Position events, millidegrees [-90000, 90000]
//   loss_timeout_ms = 1000          # no frame for this long: camera lost (reported once)
//   synthetic_gap_s = [4.0, 6.0]    # synthetic: no frames between these times (loss tests)
//   [camera.tracker]  blur_sigma_px, absolute_threshold, relative_threshold, min_area_px,
//                     max_area_px, smoothing_time_constant_ms, frames_to_switch_on,
//                     frames_to_switch_off   (see camera/flashlight_tracker.h)
#include <optional>
#include <string>
#include <string_view>

#include "camera/camera_geometry.h"
#include "camera/flashlight_tracker.h"
#include "control/util/result.h"
#include "mapping/source_error.h"

namespace hatchlight::camera {

struct CameraConfig {
  enum class Source { Libcamera, File, Synthetic };
  bool enabled = false;
  int line = 0;  // of the [camera] table, for messages
  Source source = Source::Libcamera;
  std::string camera_id = {};
  std::string path = {};
  bool loop = true;
  int width_px = 640;
  int height_px = 480;
  std::optional<double> frames_per_s = {};
  CameraIntrinsics intrinsics = {};
  CameraPose pose = {};
  TrackerConfig tracker = {};
  std::string azimuth_input = "flashlight_azimuth";
  std::string elevation_input = "flashlight_elevation";
  int loss_timeout_ms = 1000;
  std::optional<double> synthetic_gap_from_s = {};
  std::optional<double> synthetic_gap_to_s = {};
};

// No [camera] table: a disabled config. `file` is used in messages only.
control::Result<CameraConfig, mapping::SourceError> parse_camera_config(std::string_view toml_text,
                                                                        const std::string& file);
control::Result<CameraConfig, mapping::SourceError> load_camera_config(const std::string& path);

}  // namespace hatchlight::camera
