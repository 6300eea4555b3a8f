#pragma once
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// `hatchlight render`: N frames of a scene to PNG (and PFM aux buffers), timed.
void add_render_command(CLI::App& app);

}  // namespace hatchlight::app
