#pragma once
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// `hatchlight reference`: the exact CPU visibility of a scene's view, DIR/visibility.pfm.
void add_reference_command(CLI::App& app);

}  // namespace hatchlight::app
