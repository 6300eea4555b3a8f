#include "app/ctl_room_command.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <iomanip>
#include <memory>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <spdlog/spdlog.h>

#include "control/util/monotonic_clock.h"
#include "control/room/mosquitto_link.h"
#include "control/protocol.h"
#include "control/room/mqtt_settings.h"
#include "control/room/room_payload.h"
#include "control/room/room_topics.h"
#include "control/util/toml_reader.h"

namespace hatchlight::app {

namespace {

namespace room = control::room;

constexpr int kExitNoKiosks = 1;
constexpr int kExitBadRequest = 1;  // a set the kiosks would refuse: nothing is published
constexpr int kExitNoBroker = 2;
// How long `room set` waits for the broker to acknowledge its message once connected.
constexpr std::uint64_t kPublishAckTimeoutMs = 5000;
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
  std::vector<std::string> kiosks;  // --kiosk: list only these
  std::vector<std::string> pairs;   // room set: K=V ... [EXHIBIT]
  int connect_timeout_ms = 5000;
  int wait_ms = 1000;  // after connecting, how long retained statuses may take to arrive
};

[[noreturn]] void fail_room(int code, const std::string& message) {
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
      fail_room(kExitNoBroker, error.describe());
    }
    auto read = room::read_mqtt_section(root, options.config_path, room::MqttRole::Kiosk);
    if (!read) fail_room(kExitNoBroker, read.error().describe());
    settings = std::move(read).value();
  }
  if (!options.broker.empty()) {
    const std::size_t colon = options.broker.rfind(':');
    settings.host = options.broker.substr(0, colon);
    if (colon != std::string::npos) {
      try {
        settings.port = std::stoi(options.broker.substr(colon + 1));
      } catch (const std::exception&) {
        fail_room(kExitNoBroker,
                  "--broker: expected HOST or HOST:PORT, got '" + options.broker + "'");
      }
    }
  }
  if (!options.prefix.empty()) settings.prefix = options.prefix;
  if (!options.ca_file.empty()) settings.ca_file = options.ca_file;
  if (!options.username.empty()) settings.username = options.username;
  if (!options.password_file.empty()) settings.password_file = options.password_file;
  if (!options.exhibit.empty()) settings.exhibit = options.exhibit;
  if (settings.exhibit.empty())
    fail_room(kExitNoBroker, "which exhibit? give EXHIBIT or a --config with [mqtt] exhibit");
  if (std::optional<control::Error> error = room::check_name("EXHIBIT", settings.exhibit)) {
    fail_room(kExitNoBroker, error->field + ": " + error->message);
  }
  if (std::optional<control::Error> error = room::check_prefix("--prefix", settings.prefix)) {
    fail_room(kExitNoBroker, error->field + ": " + error->message);
  }
  if (!settings.password_file.empty() && settings.password.empty()) {
    auto password = room::read_password_file(settings.password_file);
    if (!password) fail_room(kExitNoBroker, password.error().describe());
    settings.password = std::move(password).value();
  }
  return settings;
}

// Polls `link` until `done()` or `deadline_ns`, handing each message that arrives to
// `on_message`; false at the deadline.
bool pump_until(
    room::MosquittoLink& link, std::uint64_t deadline_ns, const std::function<bool()>& done,
    const std::function<void(room::InboundMessage&)>& on_message = [](room::InboundMessage&) {}) {
  for (;;) {
    if (done()) return true;
    const std::uint64_t now = control::monotonic_ns();
    if (now >= deadline_ns) return false;
    std::vector<pollfd> fds;
    link.append_poll_fds(fds);
    const int left_ms = static_cast<int>((deadline_ns - now) / kNsPerMs) + 1;
    const int link_ms = link.poll_timeout_ms();
    poll(fds.data(), fds.size(), link_ms < 0 ? left_ms : std::min(link_ms, left_ms));
    for (room::InboundMessage& message : link.service(fds)) on_message(message);
  }
}

void print_room(const std::map<std::string, room::InboundMessage>& statuses) {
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

// A link to the broker as `ctl room`, connected; exits when there is no broker.
std::unique_ptr<room::MosquittoLink> connect(const RoomOptions& options,
                                             const room::MqttSettings& settings,
                                             room::LinkSettings link_settings) {
  // The link's connect/retry lines are for services' journals; ctl prints its own errors.
  spdlog::set_level(spdlog::level::err);
  std::unique_ptr<room::MosquittoLink> link;
  try {
    link = std::make_unique<room::MosquittoLink>(std::move(link_settings));
  } catch (const std::runtime_error& error) {
    fail_room(kExitNoBroker, error.what());
  }
  const std::uint64_t deadline =
      control::monotonic_ns() + std::uint64_t(options.connect_timeout_ms) * kNsPerMs;
  if (!pump_until(*link, deadline, [&] { return link->connected(); })) {
    fail_room(kExitNoBroker, "no answer from the broker " + settings.host + ":" +
                                 std::to_string(settings.port) + " within " +
                                 std::to_string(options.connect_timeout_ms) + " ms");
  }
  return link;
}

void run_room(const RoomOptions& options) {
  const room::MqttSettings settings = settings_from(options);
  for (const std::string& kiosk : options.kiosks) {
    if (std::optional<control::Error> error = room::check_name("--kiosk", kiosk)) {
      fail_room(kExitNoBroker, error->field + ": " + error->message);
    }
  }
  const std::string filter = room::status_filter(settings.prefix, settings.exhibit);
  room::LinkSettings link_settings =
      room::link_settings_for(settings, "hatchlight-ctl-room-" + std::to_string(getpid()));
  link_settings.subscriptions = {filter};
  link_settings.max_payload_bytes = room::kMaxStatusPayloadBytes;
  std::unique_ptr<room::MosquittoLink> link = connect(options, settings, std::move(link_settings));
  std::map<std::string, room::InboundMessage> statuses;
  const auto wanted = [&options](const std::string& kiosk) {
    return options.kiosks.empty() ||
           std::find(options.kiosks.begin(), options.kiosks.end(), kiosk) != options.kiosks.end();
  };
  const std::uint64_t done_at = control::monotonic_ns() + std::uint64_t(options.wait_ms) * kNsPerMs;
  pump_until(
      *link, done_at, [] { return false; },
      [&](room::InboundMessage& message) {
        std::optional<std::string> kiosk =
            room::kiosk_of_status_topic(settings.prefix, settings.exhibit, message.topic);
        if (kiosk && wanted(*kiosk) && !message.payload.empty()) {
          statuses[*kiosk] = std::move(message);
        }
      });
  std::string missing;  // of the kiosks asked for by --kiosk
  for (const std::string& kiosk : options.kiosks) {
    if (!statuses.contains(kiosk)) missing += (missing.empty() ? "'" : ", '") + kiosk + "'";
  }
  if (!statuses.empty()) print_room(statuses);
  if (!missing.empty()) fail_room(kExitNoKiosks, "no status from " + missing + " on " + filter);
  if (statuses.empty()) fail_room(kExitNoKiosks, "no kiosk has reported on " + filter);
}

// The sender's name in the room: "ctl-" and this machine's name, as a topic-level name.
std::string ctl_origin() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  std::string origin = std::string("ctl-") + host;
  for (char& c : origin) {
    const bool name_char =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    if (!name_char) c = '_';
  }
  origin.resize(std::min(origin.size(), room::kMaxNameBytes));
  return origin;
}

// `room set K=V ... [EXHIBIT]`: one control message, as the input daemon would publish it, to
// the kiosks connected now (not retained: the daemon's retained full state stays what a kiosk
// that starts later gets).
void run_room_set(RoomOptions options) {
  std::vector<std::string> pairs = options.pairs;
  if (!pairs.empty() && pairs.back().find('=') == std::string::npos) {
    options.exhibit = pairs.back();
    pairs.pop_back();
  }
  if (!options.kiosks.empty()) {
    fail_room(
        kExitBadRequest,
        "--kiosk: a set goes to the whole exhibit (every kiosk of it follows one control topic)");
  }
  const std::vector<std::string_view> views(pairs.begin(), pairs.end());
  control::Result<control::Request> request = control::parse_set_arguments(views);
  if (!request) fail_room(kExitBadRequest, request.error().field + ": " + request.error().message);
  room::ControlMessage message{ctl_origin(), room::random_session(), std::move(request).value()};
  message.request.seq = 1;
  message.request.t_ns = control::monotonic_ns();
  const std::string payload = room::encode_control_payload(message);
  // What a kiosk would refuse (a path for scene=, an over-long payload) is refused here,
  // with the kiosk's field and words, before anything is published.
  if (control::Result<room::ControlMessage> parsed = room::parse_control_payload(payload);
      !parsed) {
    fail_room(kExitBadRequest, parsed.error().field + ": " + parsed.error().message);
  }
  const room::MqttSettings settings = settings_from(options);
  const std::string topic = room::control_topic(settings.prefix, settings.exhibit);
  std::unique_ptr<room::MosquittoLink> link =
      connect(options, settings,
              room::link_settings_for(settings, "hatchlight-ctl-room-" + std::to_string(getpid())));
  link->publish_live(topic, payload);
  if (!pump_until(*link, control::monotonic_ns() + kPublishAckTimeoutMs * kNsPerMs,
                  [&] { return link->idle(); })) {
    fail_room(kExitNoBroker, "the broker did not acknowledge the message within " +
                                 std::to_string(kPublishAckTimeoutMs) + " ms");
  }
  std::cout << "published to " << topic << ": " << payload << "\n";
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
  room_command
      ->add_option("--kiosk", options->kiosks,
                   "list only this kiosk (repeat for more); exit 1 if one has not reported")
      ->allow_extra_args(false);  // one name per --kiosk: the exhibit stays positional
  room_command->add_option("exhibit", options->exhibit, "the exhibit (default: the config's)");
  CLI::App* set = room_command->add_subcommand(
      "set", "publish K=V ... (and scene=NAME) to every kiosk of the exhibit, as the daemon does");
  set->add_option("pairs", options->pairs, "KEY=VALUE ... [EXHIBIT]")->required();
  set->fallthrough();  // --broker, --config ... after `set` too
  room_command->callback([options, set] {
    if (set->parsed()) {
      run_room_set(*options);
    } else {
      run_room(*options);
    }
  });
}

}  // namespace hatchlight::app
