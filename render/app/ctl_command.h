#pragma once
// `hatchlight ctl [--socket S] set K=V ... | get K ... | status | screenshot FILE.png`: talks to a
// running renderer over the control socket and prints its replies.
// Exit status: 0 ok, 1 the renderer answered with an error (also when it refused the
// connection: "the renderer refused: clients: too many clients (32)"), 2 no renderer /
// connection failed.
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// Registers the `ctl` subcommand on `app`; its callbacks do the work.
void add_ctl_command(CLI::App& app);

}  // namespace hatchlight::app
