#include "camera/open_frame_source.h"

#include <stdexcept>

#include "camera/camera_plugin.h"
#include "camera/synthetic_source.h"

namespace hatchlight::camera {

std::unique_ptr<FrameSource> open_frame_source(const CameraConfig& config, std::int64_t epoch_ns) {
  switch (config.source) {
    case CameraConfig::Source::Synthetic: {
      SyntheticSceneConfig scene;
      scene.width_px = config.width_px;
      scene.height_px = config.height_px;
      scene.frames_per_s = config.frames_per_s.value_or(scene.frames_per_s);
      std::optional<FrameGap> gap;
      if (config.synthetic_gap_from_s)
        gap = FrameGap{*config.synthetic_gap_from_s, *config.synthetic_gap_to_s};
      return std::make_unique<SyntheticSource>(scene, gap, epoch_ns);
    }
    case CameraConfig::Source::File:
      // The file plugin (videoio), loaded now: missing, it throws saying which, like libcamera's.
      return open_camera_file_plugin(
          hl_camera_file_settings{.path = config.path.c_str(),
                                  .frames_per_s = config.frames_per_s.value_or(0.0),
                                  .loop = config.loop ? 1 : 0});
    case CameraConfig::Source::Libcamera:
      // The plugin, loaded now: absent, of another ABI or missing its libcamera, it throws
      // saying which, and the daemon lists the camera absent with that reason.
      return open_camera_plugin(hl_camera_settings{.camera_id = config.camera_id.c_str(),
                                                   .width_px = config.width_px,
                                                   .height_px = config.height_px});
  }
  throw std::runtime_error("unknown camera source");
}

}  // namespace hatchlight::camera
