#include "control/room/mqtt_settings.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>

#include "control/room/room_topics.h"

namespace hatchlight::control::room {

namespace {

constexpr int kTlsPort = 8883;

struct Fail {
  SettingsError error;
};

class SectionReader {
 public:
  SectionReader(const std::string& file, const toml::table& table) : file_(file), table_(table) {}

  [[noreturn]] void fail(const toml::node* at, std::string_view field, std::string message) const {
    const toml::source_region& where = at ? at->source() : table_.source();
    throw Fail{{file_, static_cast<int>(where.begin.line), "mqtt." + std::string(field), std::move(message)}};
  }

  void only(std::initializer_list<std::string_view> known) const {
    for (const auto& [name, node] : table_) {
      if (name.str() == "password") {
        fail(&node, "password", "put the password in a file named by password_file (mode 0600 or 0640), not here");
      }
      if (std::find(known.begin(), known.end(), name.str()) != known.end()) continue;
      std::string list;
      for (std::string_view field : known) list += (list.empty() ? "" : ", ") + std::string(field);
      fail(&node, name.str(), "unknown field (expected " + list + ")");
    }
  }

  void text(std::string_view field, std::string& out) const {
    const toml::node* node = table_.get(field);
    if (!node) return;
    const std::optional<std::string> value = node->value_exact<std::string>();
    if (!value || value->empty()) fail(node, field, "must be a non-empty string");
    out = *value;
  }

  void name(std::string_view field, std::string& out) const {
    text(field, out);
    if (const toml::node* node = table_.get(field)) {
      if (std::optional<Error> error = check_name("", out)) fail(node, field, error->message);
    }
  }

  void boolean(std::string_view field, bool& out) const {
    const toml::node* node = table_.get(field);
    if (!node) return;
    const toml::value<bool>* value = node->as_boolean();
    if (!value) fail(node, field, "must be true or false");
    out = value->get();
  }

  bool integer(std::string_view field, std::int64_t lo, std::int64_t hi, int& out) const {
    const toml::node* node = table_.get(field);
    if (!node) return false;
    const std::optional<std::int64_t> value = node->value_exact<std::int64_t>();
    if (!value || *value < lo || *value > hi) {
      fail(node, field, "must be an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
    }
    out = static_cast<int>(*value);
    return true;
  }

  void number(std::string_view field, double lo, double hi, double& out) const {
    const toml::node* node = table_.get(field);
    if (!node) return;
    const std::optional<double> value = node->value<double>();  // integers convert too
    if (!value || !std::isfinite(*value) || *value < lo || *value > hi) {
      char range[64];
      std::snprintf(range, sizeof range, "must be a number in [%g, %g]", lo, hi);
      fail(node, field, range);
    }
    out = *value;
  }

  const toml::node* node(std::string_view field) const { return table_.get(field); }

 private:
  const std::string& file_;
  const toml::table& table_;
};

}  // namespace

std::string SettingsError::describe() const {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  if (!field.empty()) text += ": " + field;
  return text + ": " + message;
}

bool MqttSettings::same_connection(const MqttSettings& o) const {
  return enabled == o.enabled && host == o.host && port == o.port && ca_file == o.ca_file &&
         username == o.username && password_file == o.password_file && prefix == o.prefix &&
         exhibit == o.exhibit && name == o.name && status_interval_s == o.status_interval_s &&
         keepalive_s == o.keepalive_s && reconnect_max_s == o.reconnect_max_s;
}

std::string default_client_name() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) return "kiosk";
  std::string name;
  for (const char* c = host; *c != '\0' && *c != '.' && name.size() < kMaxNameBytes; ++c) {
    const bool ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
                    *c == '_' || *c == '-';
    name += ok ? *c : '-';
  }
  return name.empty() ? "kiosk" : name;
}

Result<std::string, SettingsError> read_password_file(const std::string& path) {
  struct stat info {};
  if (stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
    return SettingsError{path, 0, "", "cannot read the MQTT password file"};
  }
  if ((info.st_mode & 0007) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
    return SettingsError{path, 0, "",
                         std::string("mode ") + mode +
                             " lets other users read the MQTT password; run chmod o-rwx on it"};
  }
  std::ifstream in(path);
  std::string password;
  if (!in || !std::getline(in, password)) return SettingsError{path, 0, "", "cannot read the MQTT password file"};
  if (!password.empty() && password.back() == '\r') password.pop_back();
  if (password.empty()) return SettingsError{path, 1, "", "the first line (the password) is empty"};
  return password;
}

Result<MqttSettings, SettingsError> read_mqtt_section(const toml::table& root, const std::string& file,
                                                      MqttRole role) {
  MqttSettings settings;
  const toml::node* section = root.get("mqtt");
  if (!section) return settings;
  const toml::table* table = section->as_table();
  if (!table) {
    return SettingsError{file, static_cast<int>(section->source().begin.line), "mqtt", "expected a table"};
  }
  try {
    const SectionReader reader(file, *table);
    const char* name_field = role == MqttRole::Kiosk ? "kiosk" : "origin";
    if (role == MqttRole::Kiosk) {
      reader.only({"enabled", "host", "port", "ca_file", "username", "password_file", "prefix",
                   "exhibit", "kiosk", "status_interval_s", "keepalive_s", "reconnect_max_s"});
    } else {
      reader.only({"enabled", "host", "port", "ca_file", "username", "password_file", "prefix",
                   "exhibit", "origin", "keepalive_s", "reconnect_max_s"});
    }
    reader.boolean("enabled", settings.enabled);
    reader.text("host", settings.host);
    reader.text("ca_file", settings.ca_file);
    if (!reader.integer("port", 1, 65535, settings.port) && !settings.ca_file.empty()) settings.port = kTlsPort;
    reader.text("username", settings.username);
    reader.text("password_file", settings.password_file);
    reader.text("prefix", settings.prefix);
    if (const toml::node* node = reader.node("prefix")) {
      if (std::optional<Error> error = check_prefix("", settings.prefix)) reader.fail(node, "prefix", error->message);
    }
    reader.name("exhibit", settings.exhibit);
    reader.name(name_field, settings.name);
    reader.number("status_interval_s", 0.1, 3600.0, settings.status_interval_s);
    reader.integer("keepalive_s", 5, 3600, settings.keepalive_s);
    reader.number("reconnect_max_s", 0.5, 3600.0, settings.reconnect_max_s);
    if (!settings.password_file.empty() && settings.username.empty()) {
      reader.fail(reader.node("password_file"), "username", "missing: password_file needs a username");
    }
    if (!settings.enabled) return settings;
    if (settings.exhibit.empty()) reader.fail(nullptr, "exhibit", "missing: the exhibit's name (a topic level)");
    if (settings.name.empty()) settings.name = default_client_name();
    if (!settings.ca_file.empty() && access(settings.ca_file.c_str(), R_OK) != 0) {
      reader.fail(reader.node("ca_file"), "ca_file", "cannot read '" + settings.ca_file + "'");
    }
    if (!settings.password_file.empty()) {
      Result<std::string, SettingsError> password = read_password_file(settings.password_file);
      if (!password) {
        const toml::node* at = reader.node("password_file");
        return SettingsError{file, static_cast<int>(at->source().begin.line), "mqtt.password_file",
                             password.error().describe()};
      }
      settings.password = std::move(password).value();
    }
  } catch (const Fail& fail) {
    return fail.error;
  }
  return settings;
}

}  // namespace hatchlight::control::room
