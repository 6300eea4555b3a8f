#pragma once
// The kiosk's settings file (config/hatchlight.toml). Errors name file, line and field.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "kiosk/attract_mode.h"
#include "kiosk/auto_technique_settings.h"
#include "kiosk/opening_hours.h"
#include "control/room/mqtt_settings.h"
#include "control/transport/server_limits.h"
#include "platform/display_transform.h"

namespace hatchlight::app {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RendererConfig {
  std::string platform = "auto";
  int width_px = 1280;  // offscreen platforms; kms scans out the connector's mode
  int height_px = 720;
  std::string connector;  // kms: "HDMI-A-1"; empty: the first connected
  std::string mode;       // kms: "1920x1080@60" (syntax checked here); empty: the preferred
  platform::DisplayTransform transform;  // rotation, mirror
  std::string scene = "default";
  std::string socket_path;               // empty: control::default_socket_path()
  std::string group;                     // empty: only root and our own user may connect
  AttractSettings attract;               // [attract]; off unless idle_minutes > 0
  AutoTechniqueSettings auto_technique;  // [auto]
  control::room::MqttSettings mqtt;      // [mqtt]; off unless enabled (a room of kiosks)
  // [control] idle_timeout_s: a connection with no complete request this long is closed.
  int idle_timeout_s = int(control::kDefaultIdleTimeout.count());
  // [schedule]: when the exhibit is open (the display on); none: always open.
  std::optional<OpeningHours> schedule;
};

RendererConfig load_renderer_config(const std::string& path);

// One field that differs between two configs, for a reload's log. `live`: the running kiosk
// applies it (scene, attract mode); the others take effect at the next start.
struct ConfigChange {
  std::string field;  // "exhibit.scene"
  std::string before;
  std::string after;
  bool live = false;  // exhibit.scene, attract.*, auto.*, control.idle_timeout_s, schedule
};
std::vector<ConfigChange> config_changes(const RendererConfig& before, const RendererConfig& after);

}  // namespace hatchlight::app
