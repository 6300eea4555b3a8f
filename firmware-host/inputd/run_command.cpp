#include "inputd/run_command.h"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <string>

#include <spdlog/spdlog.h>

#include "control/room/mqtt_settings.h"
#include "control/util/monotonic_clock.h"
#include "control/util/service_notifier.h"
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
std::atomic<bool> reload_requested{false};

void request_stop(int) { stop_requested = true; }
void request_reload(int) { reload_requested = true; }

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
    const toml::table root = util::parse_settings_file(config);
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

#ifndef HATCHLIGHT_HAVE_LIBLO
// A build without liblo has no OSC: say so rather than ignore an enabled [osc] silently.
void warn_if_osc_enabled(const DeviceConfig& devices, const std::string& config) {
  if (devices.osc.enabled) {
    spdlog::warn(
        "inputd: {}: [osc] is enabled, but this build has no OSC support (liblo-dev was missing "
        "when it was configured); ignoring it: set [osc] enabled = false or rebuild with "
        "liblo-dev installed",
        config);
  }
}
#endif

[[noreturn]] void fail(const std::string& message) {
  spdlog::error("{}", message);
  throw CLI::RuntimeError(1);
}

// The [mqtt] section (the mapping has already checked that the file parses).
control::Result<control::room::MqttSettings, std::string> load_room_settings(
    const std::string& config) {
  toml::table root;
  try {
    root = util::parse_settings_file(config);
  } catch (const util::SourceError& error) {
    return error.describe();
  }
  auto settings =
      control::room::read_mqtt_section(root, config, control::room::MqttRole::Publisher);
  if (!settings) return settings.error().describe();
  return std::move(settings).value();
}

// Everything inputd.toml configures, read and checked: at the start and on each SIGHUP.
struct DaemonSettings {
  mapping::Mapping mapping;
  DeviceConfig devices;
  control::room::MqttSettings room;
#ifdef HATCHLIGHT_HAVE_CAMERA
  camera::CameraConfig camera;
#endif
};

// The first error found, as FILE:LINE: field: message.
control::Result<DaemonSettings, std::string> read_settings(const std::string& config,
                                                           const RunOptions& options) {
  auto mapping = mapping::Mapping::load(config);
  if (!mapping) return mapping.error().describe();
  auto devices = load_device_config(config);
  if (!devices) return devices.error().describe();
  auto room = load_room_settings(config);
  if (!room) return room.error();
  if (options.no_socket && !room.value().enabled)
    return "--no-socket needs [mqtt] enabled = true in " + config;
#ifndef HATCHLIGHT_HAVE_LIBLO
  warn_if_osc_enabled(devices.value(), config);
#endif
#ifdef HATCHLIGHT_HAVE_CAMERA
  auto camera = camera::load_camera_config(config);
  if (!camera) return camera.error().describe();
  return DaemonSettings{std::move(mapping).value(), std::move(devices).value(),
                        std::move(room).value(), std::move(camera).value()};
#else
  warn_if_camera_enabled(config);
  return DaemonSettings{std::move(mapping).value(), std::move(devices).value(),
                        std::move(room).value()};
#endif
}

// The configured devices and camera, opened.
std::unique_ptr<LiveInputs> open_live_inputs(const DaemonSettings& settings,
                                             const std::string& config) {
#ifdef HATCHLIGHT_HAVE_CAMERA
  const bool camera_enabled = settings.camera.enabled;
#else
  const bool camera_enabled = false;
#endif
  if (settings.devices.empty() && !camera_enabled && !settings.devices.osc.enabled) {
    spdlog::warn(
        "inputd: {} configures no [gpio], [hid] or [evdev] devices and no enabled [camera] or "
        "[osc]",
        config);
  }
  const auto now_ns = static_cast<std::int64_t>(control::monotonic_ns());
  std::unique_ptr<LiveInputs> live = std::make_unique<DeviceSet>(settings.devices, now_ns);
#ifdef HATCHLIGHT_HAVE_CAMERA
  if (camera_enabled) {
    for (const std::string& input :
         {settings.camera.azimuth_input, settings.camera.elevation_input}) {
      if (!settings.mapping.maps(input)) {
        spdlog::warn(
            "inputd: {}: [camera] drives input '{}', which no [input.{}] binds; it does nothing",
            config, input, input);
      }
    }
    // The device set first, then the camera: its presence is listed after the devices.
    std::vector<std::unique_ptr<LiveInputs>> members;
    members.push_back(std::move(live));
    const camera::CameraConfig camera_config = settings.camera;
    members.push_back(std::make_unique<CameraInput>(
        camera_config,
        [camera_config, now_ns] { return camera::open_frame_source(camera_config, now_ns); },
        now_ns));
    live = std::make_unique<LiveInputGroup>(std::move(members));
  }
#endif
  return live;
}

std::unique_ptr<InputDaemon> start_daemon(DaemonSettings settings, const std::string& config,
                                          std::optional<sim::Timeline> timeline,
                                          const RunOptions& options) {
  // A timeline stands in for the devices; without one the configured devices are opened.
  std::unique_ptr<LiveInputs> live;
  if (!timeline) live = open_live_inputs(settings, config);
  try {
    return std::make_unique<InputDaemon>(std::move(settings.mapping), std::move(timeline),
                                         DaemonOptions{.socket_path = options.socket_path,
                                                       .loop = options.loop,
                                                       .local_socket = !options.no_socket,
                                                       .room = std::move(settings.room),
                                                       .osc = settings.devices.osc},
                                         std::move(live));
  } catch (const std::runtime_error& error) {
    // e.g. [mqtt] in a build without libmosquitto, or the [osc] port taken
    fail(error.what());
  }
}

void run(const RunOptions& options) {
  const std::string config = options.config.empty() ? default_config() : options.config;
  auto settings = read_settings(config, options);
  if (!settings) fail(settings.error());
  std::optional<sim::Timeline> timeline;
  if (!options.sim.empty()) {
    auto read = sim::read_timeline(options.sim);
    if (!read) fail(read.error().describe());
    timeline = std::move(read).value();
    spdlog::info("inputd: playing {} ({} events{})", options.sim, timeline->events.size(),
                 options.loop ? ", looping" : "");
  }
  const bool playing = timeline.has_value();

  // Without SA_RESTART, so poll() returns at once on a signal.
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  action.sa_handler = request_reload;
  sigaction(SIGHUP, &action, nullptr);

  util::ServiceNotifier service;
  std::unique_ptr<InputDaemon> daemon =
      start_daemon(std::move(settings).value(), config, std::move(timeline), options);
  service.ready();
  while (!stop_requested && !daemon->finished()) {
    daemon->step(kMaxWait);
    service.ping_if_due();
    if (!reload_requested.exchange(false)) continue;
    if (playing) {
      spdlog::warn("reload: playing a timeline ({}); nothing re-read", options.sim);
      continue;
    }
    service.reloading();
    auto next = read_settings(config, options);
    if (!next) {
      spdlog::error("reload: {}; keeping the running settings", next.error());
    } else {
      // The knobs keep their places: the new mapping starts from the values the old one drove,
      // so the renderer's full state on reconnect is what it showed before the reload.
      next.value().mapping.carry_over(daemon->full_state());
      daemon.reset();  // devices closed (and evdev grabs released) before they are opened again
      daemon = start_daemon(std::move(next).value(), config, std::nullopt, options);
      spdlog::info("reload: {} re-read", config);
    }
    service.ready();
  }
  service.stopping();
  if (daemon->rate_limited() > 0) {
    spdlog::info("inputd: {} message(s) refused for the renderer's rate limit went again",
                 daemon->rate_limited());
  }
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
