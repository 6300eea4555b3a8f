#include "app/ctl_room_command.h"

#include <unistd.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "control/util/monotonic_clock.h"
#include "control/room/mosquitto_link.h"
#include "control/room/mqtt_settings.h"
#include "control/room/room_payload.h"
#include "control/room/room_topics.h"
#include "control/util/toml_reader.h"

namespace hatchlight::app {

namespace {

namespace room = control::room;

constexpr int kExitNoKiosks = 1;
constexpr int kExitNoBroker = 2;
constexpr std::uint64_t kNsPerMs = 1'000'000;
// The columns printed, in order; the rest of a kiosk's status is left out.
const std::vector<std::string> kColumns = {"fps",   "frame_ms_p95", "technique", "latency_ms_p99",
                                           "scene", "room",         "rejected",  "uptime_s"};

struct RoomOptions {
  std::string config_path;
  std::string broker;  // HOST or HOST:PORT
  std::string prefix;
  std::string ca_file;
  std::string username;
  std::string password_file;
  std::string exhibit;
  int connect_timeout_ms = 5000;
  int wait_ms = 1000;  // after connecting, how long retained statuses may take to arrive
};

[[noreturn]] void fail(int code, const std::string& message) {
  std::cerr << "hatchlight ctl room: " << message << "\n";
  throw CLI::RuntimeError(code);
}

// Settings: the config file's [mqtt] (if --config), then the flags over it.
room::MqttSettings settings_from(const RoomOptions& options) {
  room::MqttSettings settings;
  if (!options.config_path.empty()) {
    toml::table root;
    try {
      root = util::parse_settings_file(options.config_path);
    } catch (const util::SourceError& error) {
      fail(kExitNoBroker, error.describe());
    }
    auto read = room::read_mqtt_section(root, options.config_path, room::MqttRole::Kiosk);
    if (!read) fail(kExitNoBroker, read.error().describe());
    settings = std::move(read).value();
  }
  if (!options.broker.empty()) {
    const std::size_t colon = options.broker.rfind(':');
    settings.host = options.broker.substr(0, colon);
    if (colon != std::string::npos) {
      try {
        settings.port = std::stoi(options.broker.substr(colon + 1));
      } catch (const std::exception&) {
        fail(kExitNoBroker, "--broker: expected HOST or HOST:PORT, got '" + options.broker + "'");
      }
    }
  }
  if (!options.prefix.empty()) settings.prefix = options.prefix;
  if (!options.ca_file.empty()) settings.ca_file = options.ca_file;
  if (!options.username.empty()) settings.username = options.username;
  if (!options.password_file.empty()) settings.password_file = options.password_file;
  if (!options.exhibit.empty()) settings.exhibit = options.exhibit;
  if (settings.exhibit.empty())
    fail(kExitNoBroker, "which exhibit? give EXHIBIT or a --config with [mqtt] exhibit");
  if (std::optional<control::Error> error = room::check_name("EXHIBIT", settings.exhibit)) {
    fail(kExitNoBroker, error->field + ": " + error->message);
  }
  if (std::optional<control::Error> error = room::check_prefix("--prefix", settings.prefix)) {
    fail(kExitNoBroker, error->field + ": " + error->message);
  }
  if (!settings.password_file.empty() && settings.password.empty()) {
    auto password = room::read_password_file(settings.password_file);
    if (!password) fail(kExitNoBroker, password.error().describe());
    settings.password = std::move(password).value();
  }
  return settings;
}

void print_room(const std::map<std::string, room::InboundMessage>& statuses,
                const std::string& topic) {
  if (statuses.empty()) fail(kExitNoKiosks, "no kiosk has reported on " + topic);
  std::vector<std::vector<std::string>> rows = {{"kiosk", "state"}};
  rows[0].insert(rows[0].end(), kColumns.begin(), kColumns.end());
  for (const auto& [kiosk, message] : statuses) {
    std::vector<std::string> row = {kiosk};
    control::Result<room::KioskStatus> status = room::parse_status_payload(message.payload);
    if (!status) {
      row.push_back("unreadable(" + status.error().field + ")");
      rows.push_back(row);
      continue;
    }
    row.push_back(status.value().online ? "online" : "offline");
    for (const std::string& column : kColumns) {
      auto field = std::find_if(status.value().fields.begin(), status.value().fields.end(),
                                [&](const control::ReplyField& f) { return f.key == column; });
      row.push_back(field == status.value().fields.end() ? "-" : field->value);
    }
    rows.push_back(row);
  }
  std::vector<std::size_t> widths(rows[0].size(), 0);
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) widths[i] = std::max(widths[i], row[i].size());
  }
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      std::cout << std::left << std::setw(static_cast<int>(i + 1 < row.size() ? widths[i] + 2 : 0))
                << row[i];
    }
    std::cout << "\n";
  }
}

void run_room(const RoomOptions& options) {
  const room::MqttSettings settings = settings_from(options);
  const std::string filter = room::status_filter(settings.prefix, settings.exhibit);
  room::LinkSettings link_settings =
      room::link_settings_for(settings, "hatchlight-ctl-room-" + std::to_string(getpid()));
  link_settings.subscriptions = {filter};
  link_settings.max_payload_bytes = room::kMaxStatusPayloadBytes;
  // The link's connect/retry lines are for services' journals; ctl prints its own errors.
  spdlog::set_level(spdlog::level::err);
  std::optional<room::MosquittoLink> link;
  try {
    link.emplace(std::move(link_settings));
  } catch (const std::runtime_error& error) {
    fail(kExitNoBroker, error.what());
  }
  std::map<std::string, room::InboundMessage> statuses;
  const std::uint64_t start = control::monotonic_ns();
  const std::uint64_t connect_deadline =
      start + std::uint64_t(options.connect_timeout_ms) * kNsPerMs;
  std::uint64_t done_at = 0;  // set once connected
  for (;;) {
    const std::uint64_t now = control::monotonic_ns();
    if (done_at == 0 && link->connected())
      done_at = now + std::uint64_t(options.wait_ms) * kNsPerMs;
    if (done_at != 0 && now >= done_at) break;
    if (done_at == 0 && now >= connect_deadline) {
      fail(kExitNoBroker, "no answer from the broker " + settings.host + ":" +
                              std::to_string(settings.port) + " within " +
                              std::to_string(options.connect_timeout_ms) + " ms");
    }
    std::vector<pollfd> fds;
    link->append_poll_fds(fds);
    int timeout_ms = link->poll_timeout_ms();
    const std::uint64_t until = done_at != 0 ? done_at : connect_deadline;
    const int left_ms = static_cast<int>((until - std::min(until, now)) / kNsPerMs) + 1;
    timeout_ms = timeout_ms < 0 ? left_ms : std::min(timeout_ms, left_ms);
    poll(fds.data(), fds.size(), timeout_ms);
    for (room::InboundMessage& message : link->service(fds)) {
      std::optional<std::string> kiosk =
          room::kiosk_of_status_topic(settings.prefix, settings.exhibit, message.topic);
      if (kiosk && !message.payload.empty()) statuses[*kiosk] = std::move(message);
    }
  }
  print_room(statuses, filter);
}

}  // namespace

void add_ctl_room_command(CLI::App& ctl) {
  auto options = std::make_shared<RoomOptions>();
  CLI::App* room_command =
      ctl.add_subcommand("room", "list the kiosks of an exhibit and their status (MQTT)");
  room_command->add_option("--config", options->config_path,
                           "a hatchlight.toml whose [mqtt] names the broker");
  room_command->add_option("--broker", options->broker,
                           "HOST or HOST:PORT (default: the config's, else localhost:1883)");
  room_command->add_option("--prefix", options->prefix,
                           "topic prefix (default: the config's, else hatchlight)");
  room_command->add_option("--ca-file", options->ca_file, "TLS: the broker's CA certificate");
  room_command->add_option("--username", options->username, "MQTT user");
  room_command->add_option("--password-file", options->password_file,
                           "file holding the MQTT password (mode o-rwx)");
  room_command
      ->add_option("--wait-ms", options->wait_ms, "how long to collect statuses after connecting")
      ->capture_default_str()
      ->check(CLI::Range(1, 60000));
  room_command->add_option("exhibit", options->exhibit, "the exhibit (default: the config's)");
  room_command->callback([options] { run_room(*options); });
}

}  // namespace hatchlight::app
