#include "app/run_command.h"

#include "app/display_options.h"

#include <grp.h>

#include <filesystem>
#include <iostream>

#include <spdlog/spdlog.h>

#include "kiosk/kiosk_loop.h"
#include "kiosk/renderer_config.h"
#include "control/transport/socket_path.h"
#include "frame/frame_stats.h"
#include "platform/display_loss.h"

namespace hatchlight::app {
namespace {

constexpr const char* kInstalledConfig = "/etc/hatchlight/hatchlight.toml";

struct RunFlags {
  std::string config_path;
  std::string platform;
  std::string scene;
  std::vector<std::string> set;
  std::string socket_path;
  int width_px = 0;
  int height_px = 0;
  std::string record_dir;
  DisplayTransformFlags transform;
};

// The settings file: --config, else the installed one if present, else none.
std::string settings_path(const RunFlags& flags) {
  if (!flags.config_path.empty()) return flags.config_path;
  return std::filesystem::exists(kInstalledConfig) ? kInstalledConfig : "";
}

// Settings: built-in defaults ← the config file ← flags given on the command line. Run at
// start and again on every SIGHUP (flags keep overriding the file).
RendererConfig settings_from(const RunFlags& flags) {
  RendererConfig config;
  std::string path = settings_path(flags);
  if (!path.empty()) config = load_renderer_config(path);
  if (!flags.platform.empty()) config.platform = flags.platform;
  if (!flags.scene.empty()) config.scene = flags.scene;
  if (!flags.socket_path.empty()) config.socket_path = flags.socket_path;
  if (config.socket_path.empty()) config.socket_path = control::default_socket_path();
  if (flags.width_px > 0) config.width_px = flags.width_px;
  if (flags.height_px > 0) config.height_px = flags.height_px;
  config.transform = flags.transform.over(config.transform);
  return config;
}

std::optional<gid_t> group_id(const std::string& name) {
  if (name.empty()) return std::nullopt;
  if (const group* entry = getgrnam(name.c_str())) return entry->gr_gid;
  spdlog::warn("control group '{}' does not exist; only root and this user may connect", name);
  return std::nullopt;
}

}  // namespace

namespace {
// The display or GPU went away (platform/display_loss.h); hatchlight.service restarts on it.
constexpr int kDisplayLostExitStatus = 3;
}  // namespace

void add_run_command(CLI::App& app) {
  auto flags = std::make_shared<RunFlags>();
  CLI::App* command =
      app.add_subcommand("run", "the kiosk: fullscreen, driven by the control socket");
  command->add_option("--config", flags->config_path,
                      std::string("settings file (default: ") + kInstalledConfig + " if present)");
  command->add_option("--platform", flags->platform, "auto, kms, surfaceless or device")
      ->check(CLI::IsMember({"auto", "kms", "surfaceless", "device"}));
  command->add_option("--scene", flags->scene, "scene name or .toml file");
  command->add_option("--set", flags->set, "initial control K=V (repeatable)");
  command->add_option("--socket", flags->socket_path, "control socket path");
  command->add_option("--width", flags->width_px, "offscreen width (px)")
      ->check(CLI::Range(16, 8192));
  command->add_option("--height", flags->height_px, "offscreen height (px)")
      ->check(CLI::Range(16, 8192));
  command->add_option("--record", flags->record_dir, "also write every frame drawn as PNG here");
  add_display_transform_options(*command, flags->transform);
  command->callback([flags] {
    RendererConfig config = settings_from(*flags);
    ExhibitOptions exhibit;
    exhibit.scene = config.scene;
    exhibit.set = flags->set;
    exhibit.platform = platform::parse_platform_kind(config.platform);
    exhibit.display = {
        {config.width_px, config.height_px}, config.connector, config.mode, config.transform};
    KioskOptions options;
    options.socket_path = config.socket_path;
    options.allowed_gid = group_id(config.group);
    options.record_dir = flags->record_dir;
    options.config = config;
    if (!settings_path(*flags).empty())
      options.reload_config = [flags] { return settings_from(*flags); };
    options.scene_overrides = flags->set;
    KioskLoop loop(open_exhibit(exhibit), std::move(options));
    int code = 0;
    try {
      code = loop.run();
    } catch (const platform::DisplayLost& lost) {
      spdlog::error("{}; exiting (status {}) so that systemd starts the kiosk afresh", lost.what(),
                    kDisplayLostExitStatus);
      code = kDisplayLostExitStatus;
    }
    std::cout << loop.stats().summary(loop.techniques_shown(), frame::peak_rss_kb()) << std::endl;
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace hatchlight::app
