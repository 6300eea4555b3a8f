#include "inputd/run_command.h"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>
#include <toml++/toml.h>

#include "control/monotonic_clock.h"
#include "control/room/mqtt_settings.h"
#include "control/socket_path.h"
#include "inputd/device_config.h"
#include "inputd/device_set.h"
#include "inputd/input_daemon.h"
#include "mapping/mapping.h"
#include "sim/timeline.h"

namespace hatchlight::inputd {

namespace {

constexpr const char* kInstalledConfig = "/etc/hatchlight/inputd.toml";
constexpr const char* kSourceTreeConfig = "config/inputd.toml";
// Upper bound on one poll() so a stop signal is noticed promptly.
constexpr std::chrono::milliseconds kMaxWait{200};

std::atomic<bool> stop_requested{false};

void request_stop(int) { stop_requested = true; }

struct RunOptions {
  std::string config;
  std::string sim;
  std::string socket_path = control::default_socket_path();
  bool loop = false;
  bool no_socket = false;
};

// The installed config, or the source tree's when run from a checkout.
std::string default_config() {
  return std::filesystem::exists(kInstalledConfig) ? kInstalledConfig : kSourceTreeConfig;
}

[[noreturn]] void fail(const std::string& message) {
  spdlog::error("{}", message);
  throw CLI::RuntimeError(1);
}

// The [mqtt] section (the mapping has already checked that the file parses).
control::room::MqttSettings load_room_settings(const std::string& config) {
  toml::table root;
  try {
    root = toml::parse_file(config);
  } catch (const toml::parse_error& error) {
    fail(config + ": " + std::string(error.description()));
  }
  auto settings = control::room::read_mqtt_section(root, config, control::room::MqttRole::Publisher);
  if (!settings) fail(settings.error().describe());
  return std::move(settings).value();
}

void run(const RunOptions& options) {
  const std::string config = options.config.empty() ? default_config() : options.config;
  auto mapping = mapping::Mapping::load(config);
  if (!mapping) fail(mapping.error().describe());
  auto devices = load_device_config(config);
  if (!devices) fail(devices.error().describe());
  control::room::MqttSettings room = load_room_settings(config);
  if (options.no_socket && !room.enabled) fail("--no-socket needs [mqtt] enabled = true in " + config);
  std::optional<sim::Timeline> timeline;
  if (!options.sim.empty()) {
    auto read = sim::read_timeline(options.sim);
    if (!read) fail(read.error().describe());
    timeline = std::move(read).value();
    spdlog::info("inputd: playing {} ({} events{})", options.sim, timeline->events.size(),
                 options.loop ? ", looping" : "");
  }

  // Without SA_RESTART, so poll() returns at once on a signal.
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  // A timeline stands in for the devices; without one the configured devices are opened.
  std::unique_ptr<LiveInputs> live;
  if (!timeline) {
    if (devices.value().empty()) spdlog::warn("inputd: {} configures no [gpio], [hid] or [evdev] devices", config);
    live = std::make_unique<DeviceSet>(std::move(devices).value(),
                                       static_cast<std::int64_t>(control::monotonic_ns()));
  }
  std::optional<InputDaemon> daemon;
  try {
    daemon.emplace(std::move(mapping).value(), std::move(timeline),
                   DaemonOptions{.socket_path = options.socket_path,
                                 .loop = options.loop,
                                 .local_socket = !options.no_socket,
                                 .room = std::move(room)},
                   std::move(live));
  } catch (const std::runtime_error& error) {  // e.g. [mqtt] in a build without libmosquitto
    fail(error.what());
  }
  while (!stop_requested && !daemon->finished()) daemon->step(kMaxWait);
  if (daemon->rejected() > 0) {
    fail("the renderer rejected " + std::to_string(daemon->rejected()) + " message(s)");
  }
  spdlog::info("inputd: {}", stop_requested ? "stopped" : "timeline done");
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run_command = app.add_subcommand("run", "map inputs to the renderer's controls");
  run_command->add_option("--config", options->config,
                          std::string("input mapping (default ") + kInstalledConfig +
                              ", else " + kSourceTreeConfig + ")");
  run_command->add_option("--sim", options->sim, "play this timeline instead of devices")
      ->check(CLI::ExistingFile);
  run_command->add_option("--socket", options->socket_path, "renderer control socket")
      ->capture_default_str()
      ->envname("HATCHLIGHT_SOCKET");
  run_command->add_flag("--loop", options->loop, "with --sim: replay the timeline forever");
  run_command->add_flag("--no-socket", options->no_socket,
                        "no renderer on this machine: publish to the room's broker only ([mqtt])");
  run_command->callback([options] { run(*options); });
}

}  // namespace hatchlight::inputd
