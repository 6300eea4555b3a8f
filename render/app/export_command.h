#pragma once
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// `hatchlight export`: the view for outside tools, DIR/scene.obj and DIR/view.json.
void add_export_command(CLI::App& app);

}  // namespace hatchlight::app
