#include "app/run_command.h"

#include <iostream>

#include "app/kiosk_loop.h"
#include "control/socket_path.h"
#include "frame/frame_stats.h"

namespace hatchlight::app {
namespace {

struct RunOptions {
  ExhibitOptions exhibit;
  std::string platform = "auto";
  std::string socket_path = control::default_socket_path();
  std::string record_dir;
};

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* command = app.add_subcommand("run", "the kiosk: fullscreen, driven by the control socket");
  command->add_option("--platform", options->platform, "auto, kms, surfaceless or device")
      ->check(CLI::IsMember({"auto", "kms", "surfaceless", "device"}))
      ->capture_default_str();
  command->add_option("--scene", options->exhibit.scene, "scene name or .toml file")
      ->capture_default_str();
  command->add_option("--set", options->exhibit.set, "initial control K=V (repeatable)");
  command->add_option("--socket", options->socket_path, "control socket path")
      ->capture_default_str();
  command->add_option("--width", options->exhibit.size.width_px, "offscreen width (px)")
      ->check(CLI::Range(16, 8192));
  command->add_option("--height", options->exhibit.size.height_px, "offscreen height (px)")
      ->check(CLI::Range(16, 8192));
  command->add_option("--record", options->record_dir, "also write every frame drawn as PNG here");
  command->callback([options] {
    options->exhibit.platform = platform::parse_platform_kind(options->platform);
    KioskLoop loop(open_exhibit(options->exhibit),
                   KioskOptions{options->socket_path, options->record_dir});
    int code = loop.run();
    std::cout << loop.stats().summary(loop.techniques_shown(), frame::peak_rss_kb()) << std::endl;
    if (code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace hatchlight::app
