#pragma once
// The [mqtt] section that config/hatchlight.toml (a kiosk) and config/inputd.toml (the daemon
// that publishes the room's control) share. Off unless `enabled = true`. Errors name file,
// line and field ("hatchlight.toml:31: mqtt.port: ..."). The password is never in the config:
// `password_file` names a file that others may not read (its mode is checked), so the config
// itself can stay world-readable; the password is never logged.
//
//   [mqtt]
//   enabled = true
//   host = "techbox.local"        port = 8883 (default 1883, or 8883 with ca_file)
//   ca_file = "/etc/hatchlight/room-ca.crt"   (set: TLS, the broker's certificate is verified)
//   username = "kiosk1"           password_file = "/etc/hatchlight/mqtt.password"
//   prefix = "hatchlight"         exhibit = "gallery"
//   kiosk = "kiosk1"              (kiosks: this screen's name; default: the host name)
//   origin = "dial"               (the daemon: its name in updates; default: the host name)
//   status_interval_s = 2         (kiosks)   keepalive_s = 30   reconnect_max_s = 10
#include <string>

#include <toml++/toml.h>

#include "control/util/result.h"
#include "control/util/source_error.h"

namespace hatchlight::control::room {

enum class MqttRole { Kiosk, Publisher };

struct MqttSettings {
  bool enabled = false;
  std::string host = "localhost";
  int port = 1883;
  std::string ca_file;  // non-empty: TLS
  std::string username;
  std::string password_file;
  std::string password;  // read from password_file; never logged
  std::string prefix = "hatchlight";
  std::string exhibit;
  std::string name;  // [mqtt] kiosk (Kiosk) or origin (Publisher)
  double status_interval_s = 2.0;
  int keepalive_s = 30;
  double reconnect_max_s = 10.0;
  // Everything but the password: a reload compares these.
  bool same_connection(const MqttSettings& other) const;
};

// "FILE:LINE: FIELD: message", the TOML reader's error.
using SettingsError = util::SourceError;

// Reads root["mqtt"] (absent: disabled). With enabled = true it also reads the password file
// and checks that ca_file is readable.
Result<MqttSettings, SettingsError> read_mqtt_section(const toml::table& root,
                                                      const std::string& file, MqttRole role);

// The first line of `path`. Refused when the file is readable or writable by others
// (mode & 0007) or is not a regular file.
Result<std::string, SettingsError> read_password_file(const std::string& path);

// This machine's host name as a topic-level name ([A-Za-z0-9._-], at most 64), "kiosk" if none.
std::string default_client_name();

}  // namespace hatchlight::control::room
