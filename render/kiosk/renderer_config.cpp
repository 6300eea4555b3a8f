#include "kiosk/renderer_config.h"

#include <set>
#include <sstream>

#include <spdlog/fmt/fmt.h>
#include <toml++/toml.h>

#include "scene/toml_file.h"

namespace hatchlight::app {
namespace {

[[noreturn]] void fail(const std::string& path, const toml::source_region& where,
                       const std::string& field, const std::string& message) {
  std::ostringstream out;
  out << path << ":" << where.begin.line << ": " << field << ": " << message;
  throw ConfigError(out.str());
}

const std::set<std::string> kKnownFields = {
    "display.platform", "display.width_px", "display.height_px", "exhibit.scene",
    "control.socket", "control.group", "attract.idle_minutes", "attract.azimuth_deg_per_s",
    "auto.cache_dir", "auto.frame_budget_ms"};

}  // namespace

RendererConfig load_renderer_config(const std::string& path) {
  const toml::table root = scene::parse_toml_file<ConfigError>(path);
  for (const auto& [section, node] : root) {
    const toml::table* table = node.as_table();
    if (table == nullptr) fail(path, node.source(), std::string(section.str()), "expected a table");
    if (section.str() == "mqtt") continue;  // read_mqtt_section() checks its own fields
    for (const auto& [key, value] : *table) {
      std::string field = std::string(section.str()) + "." + std::string(key.str());
      if (!kKnownFields.contains(field)) fail(path, value.source(), field, "unknown field");
    }
  }
  RendererConfig config;
  auto text = [&](const char* section, const char* key, std::string& out) {
    const toml::node* node = root.at_path(std::string(section) + "." + key).node();
    if (node == nullptr) return;
    std::optional<std::string> value = node->value<std::string>();
    if (!value) fail(path, node->source(), std::string(section) + "." + key, "expected a string");
    out = *value;
  };
  auto size = [&](const char* key, int& out) {
    const toml::node* node = root.at_path(std::string("display.") + key).node();
    if (node == nullptr) return;
    std::optional<int64_t> value = node->value<int64_t>();
    if (!value || *value < 16 || *value > 8192) {
      fail(path, node->source(), std::string("display.") + key, "expected an integer in [16, 8192]");
    }
    out = int(*value);
  };
  auto number = [&](const std::string& field, double low, double high, double& out) {
    const toml::node* node = root.at_path(field).node();
    if (node == nullptr) return;
    std::optional<double> value = node->value<double>();  // integers convert too
    if (!value || !(*value >= low && *value <= high)) {
      fail(path, node->source(), field, fmt::format("expected a number in [{}, {}]", low, high));
    }
    out = *value;
  };
  text("display", "platform", config.platform);
  size("width_px", config.width_px);
  size("height_px", config.height_px);
  text("exhibit", "scene", config.scene);
  text("control", "socket", config.socket_path);
  text("control", "group", config.group);
  number("attract.idle_minutes", 0.0, 24.0 * 60.0, config.attract.idle_minutes);
  number("attract.azimuth_deg_per_s", -90.0, 90.0, config.attract.azimuth_deg_per_s);
  text("auto", "cache_dir", config.auto_technique.cache_dir);
  number("auto.frame_budget_ms", 1.0, 10000.0, config.auto_technique.frame_budget_ms);
  auto mqtt = control::room::read_mqtt_section(root, path, control::room::MqttRole::Kiosk);
  if (!mqtt) throw ConfigError(mqtt.error().describe());
  config.mqtt = std::move(mqtt).value();
  if (config.platform != "auto" && config.platform != "kms" && config.platform != "surfaceless" &&
      config.platform != "device") {
    fail(path, root.at_path("display.platform").node()->source(), "display.platform",
         "expected auto, kms, surfaceless or device");
  }
  return config;
}

std::vector<ConfigChange> config_changes(const RendererConfig& before, const RendererConfig& after) {
  std::vector<ConfigChange> changes;
  auto compare = [&changes](const char* field, const auto& old_value, const auto& new_value,
                            bool live) {
    if (old_value != new_value) {
      changes.push_back({field, fmt::format("{}", old_value), fmt::format("{}", new_value), live});
    }
  };
  compare("display.platform", before.platform, after.platform, false);
  compare("display.width_px", before.width_px, after.width_px, false);
  compare("display.height_px", before.height_px, after.height_px, false);
  compare("exhibit.scene", before.scene, after.scene, true);
  compare("control.socket", before.socket_path, after.socket_path, false);
  compare("control.group", before.group, after.group, false);
  compare("attract.idle_minutes", before.attract.idle_minutes, after.attract.idle_minutes, true);
  compare("attract.azimuth_deg_per_s", before.attract.azimuth_deg_per_s,
          after.attract.azimuth_deg_per_s, true);
  compare("auto.cache_dir", before.auto_technique.cache_dir, after.auto_technique.cache_dir, true);
  compare("auto.frame_budget_ms", before.auto_technique.frame_budget_ms,
          after.auto_technique.frame_budget_ms, true);
  if (!before.mqtt.same_connection(after.mqtt)) changes.push_back({"mqtt", "(before)", "(changed)", false});
  return changes;
}

}  // namespace hatchlight::app
