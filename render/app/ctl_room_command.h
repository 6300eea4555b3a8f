#pragma once
// `hatchlight ctl room [--config F | --broker HOST[:PORT] ...] [--kiosk NAME ...] [EXHIBIT]`:
// asks the room's MQTT broker for every kiosk's retained status and prints one line per kiosk
// (with --kiosk, those only). Only subscribes. Exit status: 0 listed, 1 no kiosk (or a kiosk
// named by --kiosk) has reported, 2 no broker / bad settings.
//
// `hatchlight ctl room set K=V ... [EXHIBIT]`: publishes one control message to the exhibit's
// control topic through the daemon's payload code (control/room/room_payload.h), checked as a
// kiosk checks it first. Exit status: 0 the broker has it, 1 a value the kiosks would refuse
// (nothing published), 2 no broker / bad settings.
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// Registers `room` under the `ctl` subcommand.
void add_ctl_room_command(CLI::App& ctl);

}  // namespace hatchlight::app
