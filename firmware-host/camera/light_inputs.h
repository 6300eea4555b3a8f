#pragma once
// A tracked light direction as the daemon's inputs: two absolute Position events (azimuth and
// elevation, in millidegrees) that [input.*] bindings with action = "absolute" map onto
// light.azimuth and light.elevation, so the camera goes through the same mapping (ranges,
// clamping, initial values) as every knob. Pure.
#include <cstdint>
#include <string>
#include <vector>

#include "camera/camera_geometry.h"
#include "mapping/input_event.h"

namespace hatchlight::camera {

// Position units: millidegrees. Azimuth in [0, 360000), elevation in [-90000, 90000].
inline constexpr std::int64_t kMillidegreesPerDeg = 1000;
inline constexpr std::int64_t kAzimuthMaxMillideg = 360 * kMillidegreesPerDeg;
inline constexpr std::int64_t kElevationMaxMillideg = 90 * kMillidegreesPerDeg;

std::vector<mapping::TimedInput> light_inputs(LightDirection direction, std::int64_t t_ns,
                                              const std::string& azimuth_input,
                                              const std::string& elevation_input);

}  // namespace hatchlight::camera
