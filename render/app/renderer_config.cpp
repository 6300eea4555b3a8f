#include "app/renderer_config.h"

#include <set>
#include <sstream>

#include <toml++/toml.h>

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
    "control.socket", "control.group"};

}  // namespace

RendererConfig load_renderer_config(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& error) {
    std::ostringstream out;
    out << path << ":" << error.source().begin.line << ": " << error.description();
    throw ConfigError(out.str());
  }
  for (const auto& [section, node] : root) {
    const toml::table* table = node.as_table();
    if (table == nullptr) fail(path, node.source(), std::string(section.str()), "expected a table");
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
  text("display", "platform", config.platform);
  size("width_px", config.width_px);
  size("height_px", config.height_px);
  text("exhibit", "scene", config.scene);
  text("control", "socket", config.socket_path);
  text("control", "group", config.group);
  if (config.platform != "auto" && config.platform != "kms" && config.platform != "surfaceless" &&
      config.platform != "device") {
    fail(path, root.at_path("display.platform").node()->source(), "display.platform",
         "expected auto, kms, surfaceless or device");
  }
  return config;
}

}  // namespace hatchlight::app
