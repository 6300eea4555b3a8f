#include "control/room/room_payload.h"

#include <charconv>
#include <cstdio>
#include <optional>
#include <random>

#include "control/room/room_topics.h"
#include "control/scene_reference.h"

namespace hatchlight::control::room {

namespace {

constexpr std::size_t kSessionHexDigits = 16;

bool printable(char c) { return c >= 0x20 && c <= 0x7e; }

std::optional<Error> check_printable(std::string_view payload, std::size_t limit) {
  if (payload.size() > limit) {
    return Error{"payload",
                 std::to_string(payload.size()) + " bytes, more than " + std::to_string(limit)};
  }
  for (std::size_t i = 0; i < payload.size(); ++i) {
    if (!printable(payload[i])) {
      return Error{"payload", "non-printable byte at column " + std::to_string(i + 1)};
    }
  }
  return std::nullopt;
}

// Splits "name=value rest" at the first space; the token must start with `name=`.
std::optional<std::string_view> take_field(std::string_view& text, std::string_view name) {
  const std::size_t space = text.find(' ');
  const std::string_view token = text.substr(0, space);
  const std::string head = std::string(name) + "=";
  if (!token.starts_with(head)) return std::nullopt;
  text = space == std::string_view::npos ? std::string_view{} : text.substr(space + 1);
  return token.substr(head.size());
}

}  // namespace

std::uint64_t random_session() {
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

std::string encode_control_payload(const ControlMessage& message) {
  char session[kSessionHexDigits + 1];
  std::snprintf(session, sizeof session, "%016llx",
                static_cast<unsigned long long>(message.session));
  return "origin=" + message.origin + " session=" + session + " " + encode_request(message.request);
}

Result<ControlMessage> parse_control_payload(std::string_view payload) {
  if (std::optional<Error> error = check_printable(payload, kMaxControlPayloadBytes)) return *error;
  ControlMessage message;
  std::string_view rest = payload;
  const std::optional<std::string_view> origin = take_field(rest, "origin");
  if (!origin) return Error{"origin", "expected origin=NAME first"};
  if (std::optional<Error> error = check_name("origin", *origin)) return *error;
  message.origin = std::string(*origin);
  const std::optional<std::string_view> session = take_field(rest, "session");
  std::uint64_t session_value = 0;
  if (!session || session->size() != kSessionHexDigits ||
      std::from_chars(session->data(), session->data() + session->size(), session_value, 16).ptr !=
          session->data() + session->size()) {
    return Error{"session", "expected session=<16 hex digits> after origin"};
  }
  message.session = session_value;
  Result<Request, RequestError> request = parse_request(rest);
  if (!request) return request.error().error;
  if (request.value().command != Command::Set) {
    return Error{"command", "the control topic carries set requests only"};
  }
  if (request.value().scene) {
    if (std::optional<Error> error = check_scene_name(*request.value().scene)) return *error;
  }
  message.request = std::move(request).value();
  return message;
}

std::string encode_status_payload(const KioskStatus& status) {
  std::string line =
      std::string(status.online ? "state=online" : "state=offline") + encode_fields(status.fields);
  if (line.size() > kMaxStatusPayloadBytes) line.resize(kMaxStatusPayloadBytes);
  return line;
}

Result<KioskStatus> parse_status_payload(std::string_view payload) {
  if (std::optional<Error> error = check_printable(payload, kMaxStatusPayloadBytes)) return *error;
  KioskStatus status;
  bool first = true;
  std::size_t pos = 0;
  while (pos <= payload.size()) {
    const std::size_t space = std::min(payload.find(' ', pos), payload.size());
    const std::string_view token = payload.substr(pos, space - pos);
    pos = space + 1;
    if (token.empty()) continue;
    const std::size_t equals = token.find('=');
    if (equals == 0 || equals == std::string_view::npos) {
      return Error{std::string(token.substr(0, 64)), "expected key=value"};
    }
    const std::string_view key = token.substr(0, equals);
    const std::string_view value = token.substr(equals + 1);
    if (first) {
      if (key != "state" || (value != "online" && value != "offline")) {
        return Error{"state", "expected state=online or state=offline first"};
      }
      status.online = value == "online";
      first = false;
      continue;
    }
    status.fields.push_back({std::string(key), std::string(value)});
  }
  if (first) return Error{"state", "empty status"};
  return status;
}

}  // namespace hatchlight::control::room
