#pragma once
// The kiosk's settings file (config/hatchlight.toml). Errors name file, line and field.
#include <stdexcept>
#include <string>

namespace hatchlight::app {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RendererConfig {
  std::string platform = "auto";
  int width_px = 1280;
  int height_px = 720;
  std::string scene = "default";
  std::string socket_path;  // empty: control::default_socket_path()
  std::string group;        // empty: only root and our own user may connect
};

RendererConfig load_renderer_config(const std::string& path);

}  // namespace hatchlight::app
