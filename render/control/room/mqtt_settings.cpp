#include "control/room/mqtt_settings.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>

#include "control/room/room_topics.h"
#include "control/util/input_file.h"
#include "control/util/toml_reader.h"

namespace hatchlight::control::room {

namespace {

using util::Range;
using util::TomlReader;

constexpr int kTlsPort = 8883;

// A topic level ("gallery", "kiosk1"), if the field is there.
void read_name(const TomlReader& fields, std::string_view field, std::string& value) {
  if (!fields.non_empty_text(field, value)) return;
  if (std::optional<Error> error = check_name("", value)) {
    fields.fail(fields.node(field), field, error->message);
  }
}

MqttSettings read_settings(const TomlReader& fields, MqttRole role) {
  if (const toml::node* password = fields.table().get("password")) {
    fields.fail(password, "password",
                "put the password in a file named by password_file (mode 0600 or 0640), not here");
  }
  MqttSettings settings;
  fields.boolean("enabled", settings.enabled);
  fields.non_empty_text("host", settings.host);
  fields.non_empty_text("ca_file", settings.ca_file);
  if (!fields.integer("port", Range<int>{1, 65535}, settings.port) && !settings.ca_file.empty()) {
    settings.port = kTlsPort;
  }
  fields.non_empty_text("username", settings.username);
  fields.non_empty_text("password_file", settings.password_file);
  if (fields.non_empty_text("prefix", settings.prefix)) {
    if (std::optional<Error> error = check_prefix("", settings.prefix)) {
      fields.fail(fields.node("prefix"), "prefix", error->message);
    }
  }
  read_name(fields, "exhibit", settings.exhibit);
  read_name(fields, role == MqttRole::Kiosk ? "kiosk" : "origin", settings.name);
  if (role == MqttRole::Kiosk) {
    fields.number("status_interval_s", Range<double>{0.1, 3600.0}, settings.status_interval_s);
  }
  fields.integer("keepalive_s", Range<int>{5, 3600}, settings.keepalive_s);
  fields.number("reconnect_max_s", Range<double>{0.5, 3600.0}, settings.reconnect_max_s);
  fields.reject_unknown();
  if (!settings.password_file.empty() && settings.username.empty()) {
    fields.fail(fields.node("password_file"), "username",
                "missing: password_file needs a username");
  }
  if (!settings.enabled) return settings;
  if (settings.exhibit.empty())
    fields.fail(nullptr, "exhibit", "missing: the exhibit's name (a topic level)");
  if (settings.name.empty()) settings.name = default_client_name();
  if (!settings.ca_file.empty() && access(settings.ca_file.c_str(), R_OK) != 0) {
    fields.fail(fields.node("ca_file"), "ca_file", "cannot read '" + settings.ca_file + "'");
  }
  if (!settings.password_file.empty()) {
    Result<std::string, SettingsError> password = read_password_file(settings.password_file);
    if (!password)
      fields.fail(fields.node("password_file"), "password_file", password.error().describe());
    settings.password = std::move(password).value();
  }
  return settings;
}

}  // namespace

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
    const bool ok = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') ||
                    (*c >= '0' && *c <= '9') || *c == '_' || *c == '-';
    name += ok ? *c : '-';
  }
  return name.empty() ? "kiosk" : name;
}

Result<std::string, SettingsError> read_password_file(const std::string& path) {
  // One line; a kilobyte is more than any password and refuses a wrong path unread.
  constexpr std::size_t kMaxPasswordFileBytes = 1024;
  auto text = util::read_input_file(path, kMaxPasswordFileBytes, "an MQTT password file");
  if (!text) return text.error();
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) {
    return SettingsError{path, 0, "", "cannot read the MQTT password file"};
  }
  if ((info.st_mode & 0007) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
    return SettingsError{path, 0, "",
                         std::string("mode ") + mode +
                             " lets other users read the MQTT password; run chmod o-rwx on it"};
  }
  std::string password = text.value().substr(0, text.value().find('\n'));
  if (!password.empty() && password.back() == '\r') password.pop_back();
  if (password.empty()) return SettingsError{path, 1, "", "the first line (the password) is empty"};
  return password;
}

Result<MqttSettings, SettingsError> read_mqtt_section(const toml::table& root,
                                                      const std::string& file, MqttRole role) {
  return util::as_result([&] {
    const std::optional<TomlReader> section =
        TomlReader(file, "", root, util::kDaemonWording).section("mqtt");
    return section ? read_settings(*section, role) : MqttSettings{};
  });
}

}  // namespace hatchlight::control::room
