#pragma once
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// `hatchlight run`: the kiosk. Serves the control socket, draws only when something changed,
// otherwise sleeps in poll().
void add_run_command(CLI::App& app);

}  // namespace hatchlight::app
