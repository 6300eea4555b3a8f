#include "camera/light_inputs.h"

#include <algorithm>
#include <cmath>

namespace hatchlight::camera {

std::vector<mapping::TimedInput> light_inputs(LightDirection direction, std::int64_t t_ns,
                                              const std::string& azimuth_input,
                                              const std::string& elevation_input) {
  std::int64_t azimuth =
      std::llround(direction.azimuth_deg * kMillidegreesPerDeg) % kAzimuthMaxMillideg;
  if (azimuth < 0) azimuth += kAzimuthMaxMillideg;
  const std::int64_t elevation =
      std::clamp<std::int64_t>(std::llround(direction.elevation_deg * kMillidegreesPerDeg),
                               -kElevationMaxMillideg, kElevationMaxMillideg);
  using Kind = mapping::InputEvent::Kind;
  return {
      {t_ns,
       {.input = azimuth_input,
        .kind = Kind::Position,
        .position = azimuth,
        .position_min = 0,
        .position_max = kAzimuthMaxMillideg}},
      {t_ns,
       {.input = elevation_input,
        .kind = Kind::Position,
        .position = elevation,
        .position_min = -kElevationMaxMillideg,
        .position_max = kElevationMaxMillideg}},
  };
}

}  // namespace hatchlight::camera
