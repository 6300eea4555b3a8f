#pragma once
// `hatchlight-inputd decode-hid FILE`: decodes an hid-recorder file into one JSON object per
// input report, using the same descriptor parser and report decoder as the live daemon.
#include <CLI/CLI.hpp>

namespace hatchlight::hid {

// Registers the `decode-hid` subcommand on `app`; its callback does the work.
void add_decode_hid_command(CLI::App& app);

}  // namespace hatchlight::hid
