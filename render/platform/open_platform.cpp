#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "platform/offscreen_platforms.h"

namespace hatchlight::platform {

PlatformKind parse_platform_kind(std::string_view name) {
  if (name == "auto") return PlatformKind::Auto;
  if (name == "kms") return PlatformKind::Kms;
  if (name == "surfaceless") return PlatformKind::Surfaceless;
  if (name == "device") return PlatformKind::Device;
  throw PlatformError("unknown platform '" + std::string(name) +
                      "' (expected auto, kms, surfaceless or device)");
}

std::string DisplayPlatform::mode_name() const {
  return fmt::format("{}x{}", width_px(), height_px());
}

#ifndef HATCHLIGHT_HAVE_KMS
std::unique_ptr<DisplayPlatform> open_kms_platform(const DisplaySettings&) {
  throw PlatformError("kms: this build has no GBM/libdrm (see the configure summary)");
}
bool kms_display_connected() { return false; }
#endif

std::unique_ptr<DisplayPlatform> open_platform(PlatformKind kind, const DisplaySettings& settings) {
  switch (kind) {
    case PlatformKind::Kms:
      return open_kms_platform(settings);
    case PlatformKind::Surfaceless:
      return open_surfaceless_platform(settings);
    case PlatformKind::Device:
      return open_device_platform(settings);
    case PlatformKind::Auto:
      break;
  }
  if (kms_display_connected()) return open_kms_platform(settings);
  spdlog::info("platform auto: no connected display, rendering surfaceless");
  return open_surfaceless_platform(settings);
}

}  // namespace hatchlight::platform
