#include "inputd/run_command.h"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "control/util/monotonic_clock.h"
#include "control/room/mqtt_settings.h"
#include "control/transport/socket_path.h"
#include "control/util/toml_reader.h"
#include "inputd/device_config.h"
#include "inputd/device_set.h"
#include "inputd/input_daemon.h"
#include "inputd/live_input_group.h"
#ifdef HATCHLIGHT_HAVE_CAMERA
#include "camera/camera_config.h"
#include "camera/open_frame_source.h"
#include "inputd/camera_input.h"
#endif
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

#ifndef HATCHLIGHT_HAVE_CAMERA
// A build without OpenCV has no camera: say so rather than ignore an enabled [camera] silently.
void warn_if_camera_enabled(const std::string& config) {
  try {
    const toml::table root = util::parse_toml_file(config);
    if (root["camera"]["enabled"].value_or(false)) {
      spdlog::warn(
          "inputd: {}: [camera] is enabled, but this build has no camera support (OpenCV core, "
          "imgproc "
          "and videoio were not found when it was built); ignoring it",
          config);
    }
  } catch (const util::SourceError&) {
    // The mapping has already read this file and reported any syntax error.
  }
}
#endif

[[noreturn]] void fail(const std::string& message) {
  spdlog::error("{}", message);
  throw CLI::RuntimeError(1);
}

// The [mqtt] section (the mapping has already checked that the file parses).
control::room::MqttSettings load_room_settings(const std::string& config) {
  toml::table root;
  try {
    root = util::parse_toml_file(config);
  } catch (const util::SourceError& error) {
    fail(error.describe());
  }
  auto settings =
      control::room::read_mqtt_section(root, config, control::room::MqttRole::Publisher);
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
  if (options.no_socket && !room.enabled)
    fail("--no-socket needs [mqtt] enabled = true in " + config);
#ifdef HATCHLIGHT_HAVE_CAMERA
  auto camera = camera::load_camera_config(config);
  if (!camera) fail(camera.error().describe());
  const bool camera_enabled = camera.value().enabled;
#else
  const bool camera_enabled = false;
  warn_if_camera_enabled(config);
#endif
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
    if (devices.value().empty() && !camera_enabled) {
      spdlog::warn(
          "inputd: {} configures no [gpio], [hid] or [evdev] devices and no enabled [camera]",
          config);
    }
    const auto now_ns = static_cast<std::int64_t>(control::monotonic_ns());
    live = std::make_unique<DeviceSet>(std::move(devices).value(), now_ns);
#ifdef HATCHLIGHT_HAVE_CAMERA
    if (camera_enabled) {
      for (const std::string& input :
           {camera.value().azimuth_input, camera.value().elevation_input}) {
        if (!mapping.value().maps(input)) {
          spdlog::warn(
              "inputd: {}: [camera] drives input '{}', which no [input.{}] binds; it does nothing",
              config, input, input);
        }
      }
      // The device set first, then the camera: its presence is listed after the devices.
      std::vector<std::unique_ptr<LiveInputs>> members;
      members.push_back(std::move(live));
      const camera::CameraConfig camera_config = camera.value();
      // The camera's loss timeout runs from now, not from before the device scan (which can
      // take a while): a stale start would report a loss before the first frame was due.
      members.push_back(std::make_unique<CameraInput>(
          camera_config,
          [camera_config, now_ns] { return camera::open_frame_source(camera_config, now_ns); },
          static_cast<std::int64_t>(control::monotonic_ns())));
      live = std::make_unique<LiveInputGroup>(std::move(members));
    }
#endif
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
                          std::string("input mapping (default ") + kInstalledConfig + ", else " +
                              kSourceTreeConfig + ")");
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
