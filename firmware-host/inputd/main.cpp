// hatchlight-inputd: turns knobs, HID controllers and sim timelines into control messages.
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "gpio/replay_gpio_command.h"
#include "hid/decode_hid_command.h"
#include "inputd/run_command.h"

int main(int argc, char** argv) {
  // Logs go to stderr (journald keeps them); stdout carries results only (replay-gpio,
  // decode-hid print their output there).
  spdlog::set_default_logger(spdlog::stderr_color_mt("hatchlight-inputd"));
  CLI::App app{"hatchlight-inputd: knobs, HID controllers and sim timelines into control messages"};
  app.set_version_flag("--version", std::string("hatchlight-inputd ") + HATCHLIGHT_VERSION);
  app.require_subcommand(1);
  hatchlight::inputd::add_run_command(app);
  hatchlight::gpio::add_replay_gpio_command(app);
  hatchlight::hid::add_decode_hid_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
