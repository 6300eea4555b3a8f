#pragma once
// The options `hatchlight reference` and `export` share with `hatchlight render`:
// --scene, --set, --width, --height.
#include <CLI/CLI.hpp>

#include "reference/scene_view.h"

namespace hatchlight::reference {

void add_scene_view_options(CLI::App& command, SceneViewOptions& options);

}  // namespace hatchlight::reference
