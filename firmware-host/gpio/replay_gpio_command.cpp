#include "gpio/replay_gpio_command.h"

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "control/util/input_file.h"
#include "gpio/gpio_trace.h"
#include "gpio/rotary_encoder.h"

namespace hatchlight::gpio {

namespace {

struct ReplayOptions {
  std::string trace_path;
  int steps_per_detent = 4;
};

// Exit status for unusable input, so scripts can tell it from a crash.
constexpr int kBadInputExitCode = 2;

void replay(const ReplayOptions& options) {
  auto text = util::read_input_file(options.trace_path, kMaxGpioTraceBytes, "a GPIO trace");
  if (!text) {
    std::cerr << "replay-gpio: " << text.error().describe() << '\n';
    throw CLI::RuntimeError(kBadInputExitCode);
  }
  GpioTrace trace;
  try {
    std::istringstream file(std::move(text).value());
    trace = parse_gpio_trace(file, options.trace_path);
  } catch (const GpioTraceError& error) {
    std::cerr << "replay-gpio: " << error.what() << '\n';
    throw CLI::RuntimeError(kBadInputExitCode);
  }
  RotaryEncoderConfig config;
  config.quadrature.transitions_per_detent = options.steps_per_detent;
  long long total = 0;
  std::ostringstream out;
  for (const EncoderStep& step : decode_edges(config, trace.initial, trace.events)) {
    out << step.t_ns << (step.direction > 0 ? " +1\n" : " -1\n");
    total += step.direction;
  }
  out << "total " << total << '\n';
  std::cout << out.str() << std::flush;
}

}  // namespace

void add_replay_gpio_command(CLI::App& app) {
  auto options = std::make_shared<ReplayOptions>();
  CLI::App* command = app.add_subcommand(
      "replay-gpio", "Decode an encoder edge trace: one line per detent step, then the net total");
  command
      ->add_option("TRACE", options->trace_path,
                   "Trace file: '<t_ns> <A|B|SW> <rising|falling>' lines")
      ->required();
  command
      ->add_option(
          "--steps-per-detent", options->steps_per_detent,
          "Quadrature transitions per detent: 4 (full cycle), 2 (detents at 00 and 11) or 1")
      ->check(CLI::IsMember({1, 2, 4}))
      ->capture_default_str();
  command->callback([options] { replay(*options); });
}

}  // namespace hatchlight::gpio
