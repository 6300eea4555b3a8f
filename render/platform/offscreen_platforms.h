#pragma once
#include <memory>

#include "platform/display_platform.h"

namespace hatchlight::platform {

std::unique_ptr<DisplayPlatform> open_surfaceless_platform(const DisplaySettings& settings);
std::unique_ptr<DisplayPlatform> open_device_platform(const DisplaySettings& settings);
// Present only when the build found GBM and libdrm.
std::unique_ptr<DisplayPlatform> open_kms_platform(const DisplaySettings& settings);
bool kms_display_connected();

}  // namespace hatchlight::platform
