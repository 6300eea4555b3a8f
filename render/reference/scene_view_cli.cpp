#include "reference/scene_view_cli.h"

namespace hatchlight::reference {

void add_scene_view_options(CLI::App& command, SceneViewOptions& options) {
  command.add_option("--scene", options.scene, "scene name or .toml file")->capture_default_str();
  command.add_option("--set", options.set, "control K=V (repeatable)");
  command.add_option("--width", options.width_px, "width in pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  command.add_option("--height", options.height_px, "height in pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
}

}  // namespace hatchlight::reference
