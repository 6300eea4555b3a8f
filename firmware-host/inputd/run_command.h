#pragma once
// `hatchlight-inputd run [--config F] [--sim TIMELINE] [--socket S] [--loop]`: the daemon.
#include <CLI/CLI.hpp>

namespace hatchlight::inputd {

// Registers the `run` subcommand on `app`; its callback runs the event loop until a --sim
// timeline is done (exit 0), or until SIGINT/SIGTERM.
void add_run_command(CLI::App& app);

}  // namespace hatchlight::inputd
