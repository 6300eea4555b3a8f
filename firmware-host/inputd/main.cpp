// hatchlight-inputd: turns knobs, HID controllers and sim timelines into control messages.
#include <string>

#include <CLI/CLI.hpp>

#include "control/util/build_version.h"
#include "control/util/logging.h"
#include "gpio/replay_gpio_command.h"
#include "hid/decode_hid_command.h"
#include "inputd/run_command.h"

int main(int argc, char** argv) {
  // Logs go to stderr (the journal, under systemd); stdout carries results only (replay-gpio,
  // decode-hid print their output there).
  hatchlight::util::start_logging("hatchlight-inputd", "[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
  CLI::App app{"hatchlight-inputd: knobs, HID controllers and sim timelines into control messages"};
  app.set_version_flag("--version", hatchlight::util::version_text("hatchlight-inputd"));
  app.require_subcommand(1);
  hatchlight::util::add_log_level_option(app);
  hatchlight::inputd::add_run_command(app);
  hatchlight::gpio::add_replay_gpio_command(app);
  hatchlight::hid::add_decode_hid_command(app);
  CLI11_PARSE(app, argc, argv);
  return 0;
}
