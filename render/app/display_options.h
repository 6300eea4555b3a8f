#pragma once
// `--rotation DEG` and `--mirror MODE`, which `render` and `run` both take: checked while the
// command line is parsed, errors naming the option ("--rotation: expected 0, 90, 180 or 270,
// got '45'").
#include <optional>

#include <CLI/CLI.hpp>

#include "platform/display_transform.h"

namespace hatchlight::app {

struct DisplayTransformFlags {
  std::optional<int> rotation_deg;
  std::optional<platform::Mirror> mirror;

  // `base` (the settings file's, or the identity) with the flags given laid over it.
  platform::DisplayTransform over(platform::DisplayTransform base) const;
};

void add_display_transform_options(CLI::App& command, DisplayTransformFlags& flags);

}  // namespace hatchlight::app
