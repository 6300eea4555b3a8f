#pragma once
// `hatchlight-inputd replay-gpio TRACE [--steps-per-detent K]`: decodes a recorded or
// generated GPIO edge trace with the same quadrature decoder the live daemon uses.
#include <CLI/CLI.hpp>

namespace hatchlight::gpio {

// Registers the `replay-gpio` subcommand on `app`; its callback does the work.
void add_replay_gpio_command(CLI::App& app);

}  // namespace hatchlight::gpio
