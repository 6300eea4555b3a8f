#pragma once
#include <memory>

#include "platform/display_platform.h"

namespace hatchlight::platform {

std::unique_ptr<DisplayPlatform> open_surfaceless_platform(OffscreenSize size);
std::unique_ptr<DisplayPlatform> open_device_platform(OffscreenSize size);
// Present only when the build found GBM and libdrm.
std::unique_ptr<DisplayPlatform> open_kms_platform();
bool kms_display_connected();

}  // namespace hatchlight::platform
