#pragma once
// `hatchlight ctl room [--config F | --broker HOST[:PORT] ...] [EXHIBIT]`: asks the room's MQTT
// broker for every kiosk's retained status and prints one line per kiosk. Only subscribes.
// Exit status: 0 listed, 1 no kiosk has reported, 2 no broker / bad settings.
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// Registers `room` under the `ctl` subcommand.
void add_ctl_room_command(CLI::App& ctl);

}  // namespace hatchlight::app
