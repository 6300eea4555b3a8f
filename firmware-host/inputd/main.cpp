// hatchlight-inputd: turns knobs, HID controllers and sim timelines into control messages.
#include <CLI/CLI.hpp>

#include "inputd/run_command.h"
#ifdef HATCHLIGHT_HAVE_GPIO_COMMANDS
#include "gpio/replay_gpio_command.h"
#endif
#ifdef HATCHLIGHT_HAVE_HID_COMMANDS
#include "hid/decode_hid_command.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{"hatchlight-inputd"};
  app.require_subcommand(1);
  hatchlight::inputd::add_run_command(app);
#ifdef HATCHLIGHT_HAVE_GPIO_COMMANDS
  hatchlight::gpio::add_replay_gpio_command(app);
#endif
#ifdef HATCHLIGHT_HAVE_HID_COMMANDS
  hatchlight::hid::add_decode_hid_command(app);
#endif
  CLI11_PARSE(app, argc, argv);
  return 0;
}
