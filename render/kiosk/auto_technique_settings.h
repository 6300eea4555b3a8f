#pragma once
// [auto] in hatchlight.toml: where technique=auto finds its bench tables and the frame budget
// it chooses for.
#include <string>

namespace hatchlight::app {

struct AutoTechniqueSettings {
  std::string cache_dir = "/var/cache/hatchlight";
  // A moving light's frame (visibility and ink) must fit this; 33 ms holds 30 frames/s.
  double frame_budget_ms = 33.0;
  bool operator==(const AutoTechniqueSettings&) const = default;
};

}  // namespace hatchlight::app
