#pragma once
// The frame source a [camera] table names. Throws std::runtime_error saying why it cannot be
// opened (no camera, bad file, the libcamera or file plugin absent or unusable:
// CameraPluginUnavailable).
#include <cstdint>
#include <memory>

#include "camera/camera_config.h"
#include "camera/frame_source.h"

namespace hatchlight::camera {

// `epoch_ns`: when the daemon started; a synthetic gap is timed from it, so a reopened
// synthetic source keeps the same schedule.
std::unique_ptr<FrameSource> open_frame_source(const CameraConfig& config, std::int64_t epoch_ns);

}  // namespace hatchlight::camera
