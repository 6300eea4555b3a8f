// The [camera] table of inputd.toml: parsed or rejected with a SourceError naming a line and a
// camera.* field; a parsed config builds its geometry and tracker without crashing.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "camera/camera_config.h"
#include "camera/camera_geometry.h"
#include "camera/flashlight_tracker.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto config = hatchlight::camera::parse_camera_config(text, "fuzz.toml");
  if (config) {
    const hatchlight::camera::CameraGeometry geometry(config.value().intrinsics,
                                                      config.value().pose);
    geometry.direction_of({0.0, 0.0});
    hatchlight::camera::FlashlightTracker tracker(config.value().tracker);
  } else if (config.error().field.rfind("camera", 0) != 0 && config.error().field != "") {
    __builtin_trap();  // every error names a camera.* field (or none, for TOML syntax)
  }
  return 0;
}
