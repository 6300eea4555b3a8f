#include "control/protocol.h"

#include <algorithm>
#include <charconv>
#include <optional>
#include <system_error>

#include "control/scene_reference.h"
#include "control/text_escape.h"

namespace hatchlight::control {

namespace {

bool printable(char c) { return c >= 0x20 && c <= 0x7e; }

// Checks the properties every line shares: bounded length, printable ASCII only.
std::optional<Error> check_line(std::string_view line) {
  if (line.size() + 1 > kMaxLineBytes) {
    return Error{"line", "longer than " + std::to_string(kMaxLineBytes) + " bytes"};
  }
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (!printable(line[i])) {
      return Error{"line", "non-printable byte at column " + std::to_string(i + 1)};
    }
  }
  if (line.find_first_not_of(' ') == std::string_view::npos) return Error{"line", "empty"};
  return std::nullopt;
}

// Space-separated tokens; runs of spaces count as one so hand-typed requests work.
std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t pos = 0;
  while (pos < line.size()) {
    const std::size_t start = line.find_first_not_of(' ', pos);
    if (start == std::string_view::npos) break;
    const std::size_t end = std::min(line.find(' ', start), line.size());
    tokens.push_back(line.substr(start, end - start));
    pos = end;
  }
  return tokens;
}

std::optional<std::uint64_t> parse_u64(std::string_view text) {
  std::uint64_t value = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::string quoted(std::string_view token) {
  return "'" + std::string(token.substr(0, kQuotedTokenMaxBytes)) + "'";
}

std::optional<Command> parse_command(std::string_view name) {
  for (Command command :
       {Command::Set, Command::Get, Command::Status, Command::Screenshot, Command::Devices}) {
    if (command_name(command) == name) return command;
  }
  return std::nullopt;
}

// "scene=": a set's scene pair, the one pair that is not a vocabulary key.
const std::string& scene_prefix() {
  static const std::string prefix = std::string(kSceneField) + "=";
  return prefix;
}

bool device_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

// "name=connected", "name=absent" or "name=absent:WHY" (WHY escaped: text_escape.h).
Result<DevicePresence> parse_device(std::string_view token) {
  const std::size_t equals = token.find('=');
  const std::string_view name = token.substr(0, equals);
  if (equals == std::string_view::npos || name.empty()) {
    return Error{std::string(token.substr(0, kQuotedTokenMaxBytes)),
                 "expected name=connected|absent"};
  }
  if (name.size() > kMaxDeviceNameBytes ||
      !std::all_of(name.begin(), name.end(), device_name_char)) {
    return Error{std::string(name.substr(0, kQuotedTokenMaxBytes)),
                 "device names are up to 64 of A-Z a-z 0-9 . _ -"};
  }
  const std::string_view value = token.substr(equals + 1);
  const std::size_t colon = value.find(':');
  const std::string_view state = value.substr(0, colon);
  if (state != "connected" && state != "absent") {
    return Error{std::string(name), "expected connected or absent, got " + quoted(state)};
  }
  DevicePresence device{std::string(name), state == "connected"};
  if (colon == std::string_view::npos) return device;
  if (device.connected) return Error{std::string(name), "only an absent device says why"};
  std::optional<std::string> reason = unescape_text(value.substr(colon + 1));
  if (!reason) {
    return Error{std::string(name), "why: expected %XX (two hex digits) after '%', and ',' as %2C"};
  }
  if (reason->size() > kMaxAbsentReasonBytes) {
    return Error{std::string(name),
                 "why is longer than " + std::to_string(kMaxAbsentReasonBytes) + " bytes"};
  }
  device.absent_reason = std::move(*reason);
  return device;
}

// Fills request.assignments or request.keys from the tokens after the command name.
std::optional<Error> parse_arguments(Request& request, std::span<const std::string_view> args) {
  const std::string name(command_name(request.command));
  switch (request.command) {
    case Command::Set:
      if (args.empty()) return Error{"arguments", "set needs at least one key=value"};
      for (std::string_view token : args) {
        if (token.starts_with(scene_prefix())) {
          if (request.scene) return Error{std::string(kSceneField), "key given twice"};
          const std::string_view reference = token.substr(scene_prefix().size());
          if (std::optional<Error> error = check_scene_reference(reference)) return error;
          request.scene = std::string(reference);
          continue;
        }
        Result<Assignment> assignment = parse_assignment(token);
        if (!assignment) return assignment.error();
        for (const Assignment& earlier : request.assignments) {
          if (earlier.key == assignment.value().key) {
            return Error{earlier.key, "key given twice"};
          }
        }
        request.assignments.push_back(std::move(assignment).value());
      }
      return std::nullopt;
    case Command::Get:
      if (args.empty()) return Error{"arguments", "get needs at least one key"};
      for (std::string_view key : args) {
        if (!find_key(key))
          return Error{std::string(key.substr(0, kQuotedTokenMaxBytes)), "unknown key"};
        for (const std::string& earlier : request.keys) {
          if (earlier == key) return Error{earlier, "key given twice"};
        }
        request.keys.emplace_back(key);
      }
      return std::nullopt;
    case Command::Devices:
      for (std::string_view token : args) {
        Result<DevicePresence> device = parse_device(token);
        if (!device) return device.error();
        for (const DevicePresence& earlier : request.devices) {
          if (earlier.name == device.value().name) return Error{earlier.name, "device given twice"};
        }
        request.devices.push_back(std::move(device).value());
      }
      return std::nullopt;
    case Command::Status:
    case Command::Screenshot:
      if (!args.empty()) return Error{"arguments", name + " takes no arguments"};
      return std::nullopt;
  }
  return Error{"command", "unknown command"};
}

// Replaces what would break the token structure of a reply line.
std::string as_token(std::string_view text, bool is_key) {
  std::string token(text);
  for (char& c : token) {
    if (!printable(c) || c == ' ' || (is_key && c == '=')) c = '_';
  }
  if (token.empty() && is_key) token = "_";
  return token;
}

std::string as_message(std::string_view text) {
  std::string message(text);
  for (char& c : message) {
    if (!printable(c)) c = ' ';
  }
  return message;
}

}  // namespace

std::string_view command_name(Command command) {
  switch (command) {
    case Command::Set:
      return "set";
    case Command::Get:
      return "get";
    case Command::Status:
      return "status";
    case Command::Screenshot:
      return "screenshot";
    case Command::Devices:
      return "devices";
  }
  return "?";
}

Result<Request, RequestError> parse_request(std::string_view line) {
  if (std::optional<Error> error = check_line(line)) return RequestError{0, *error};
  const std::vector<std::string_view> tokens = split_tokens(line);
  if (tokens[0] != kProtocolVersion) {
    return RequestError{0,
                        {"version", "unsupported protocol " + quoted(tokens[0]) + ", expected " +
                                        std::string(kProtocolVersion)}};
  }
  Request request;
  std::optional<std::uint64_t> seq = tokens.size() > 1 ? parse_u64(tokens[1]) : std::nullopt;
  if (!seq) return RequestError{0, {"seq", "expected an unsigned 64-bit sequence number"}};
  request.seq = *seq;
  std::optional<std::uint64_t> t_ns = tokens.size() > 2 ? parse_u64(tokens[2]) : std::nullopt;
  if (!t_ns) {
    return RequestError{request.seq, {"t_ns", "expected monotonic nanoseconds (0 when none)"}};
  }
  request.t_ns = *t_ns;
  std::optional<Command> command = tokens.size() > 3 ? parse_command(tokens[3]) : std::nullopt;
  if (!command) {
    return RequestError{request.seq,
                        {"command", "expected set, get, status, screenshot or devices"}};
  }
  request.command = *command;
  const std::span<const std::string_view> args(tokens.begin() + 4, tokens.end());
  if (std::optional<Error> error = parse_arguments(request, args)) {
    return RequestError{request.seq, *error};
  }
  return request;
}

std::string encode_request(const Request& request) {
  std::string line = std::string(kProtocolVersion) + " " + std::to_string(request.seq) + " " +
                     std::to_string(request.t_ns) + " " +
                     std::string(command_name(request.command));
  if (request.command == Command::Set && request.scene)
    line += " " + scene_prefix() + *request.scene;
  if (request.command == Command::Set && !request.assignments.empty()) {
    line += " " + encode_update(request.assignments);
  }
  if (request.command == Command::Get) {
    for (const std::string& key : request.keys) line += " " + key;
  }
  if (request.command == Command::Devices) {
    for (const DevicePresence& device : request.devices) {
      line += " " + device.name + (device.connected ? "=connected" : "=absent");
      if (!device.connected && !device.absent_reason.empty()) {
        line += ":" + escape_text(
                          std::string_view(device.absent_reason).substr(0, kMaxAbsentReasonBytes));
      }
    }
  }
  return line;
}

Result<Request> parse_set_arguments(std::span<const std::string_view> pairs) {
  Request request{.command = Command::Set};
  if (std::optional<Error> error = parse_arguments(request, pairs)) return *error;
  return request;
}

Reply Reply::ok(std::uint64_t seq, std::vector<ReplyField> fields) {
  Reply reply;
  reply.seq = seq;
  reply.fields = std::move(fields);
  return reply;
}

Reply Reply::failure(std::uint64_t seq, Error error) {
  Reply reply;
  reply.kind = Kind::Error;
  reply.seq = seq;
  reply.error = std::move(error);
  return reply;
}

Reply Reply::png_header(std::uint64_t seq, std::uint64_t nbytes) {
  Reply reply;
  reply.kind = Kind::Png;
  reply.seq = seq;
  reply.png_bytes = nbytes;
  return reply;
}

std::vector<ReplyField> to_fields(const Update& update) {
  std::vector<ReplyField> fields;
  for (const Assignment& assignment : update) {
    fields.push_back({assignment.key, format_value(assignment.value)});
  }
  return fields;
}

Result<Reply> parse_reply(std::string_view line) {
  if (std::optional<Error> error = check_line(line)) return *error;
  const std::vector<std::string_view> tokens = split_tokens(line);
  const std::string_view kind = tokens[0];
  std::optional<std::uint64_t> seq = tokens.size() > 1 ? parse_u64(tokens[1]) : std::nullopt;
  if (!seq) return Error{"seq", "expected an unsigned 64-bit sequence number"};
  if (kind == "ok") {
    std::vector<ReplyField> fields;
    for (std::size_t i = 2; i < tokens.size(); ++i) {
      const std::size_t equals = tokens[i].find('=');
      if (equals == 0 || equals == std::string_view::npos) {
        return Error{std::string(tokens[i].substr(0, kQuotedTokenMaxBytes)), "expected key=value"};
      }
      fields.push_back(
          {std::string(tokens[i].substr(0, equals)), std::string(tokens[i].substr(equals + 1))});
    }
    return Reply::ok(*seq, std::move(fields));
  }
  if (kind == "error") {
    if (tokens.size() < 3) return Error{"field", "error reply without a field"};
    // The message is the exact rest of the line after the field token and one space.
    const std::size_t field_end =
        static_cast<std::size_t>(tokens[2].data() - line.data()) + tokens[2].size();
    const std::string_view message =
        field_end < line.size() ? line.substr(field_end + 1) : std::string_view{};
    return Reply::failure(*seq, {std::string(tokens[2]), std::string(message)});
  }
  if (kind == "png") {
    std::optional<std::uint64_t> nbytes = tokens.size() == 3 ? parse_u64(tokens[2]) : std::nullopt;
    if (!nbytes) return Error{"nbytes", "expected the payload size"};
    if (*nbytes > kMaxPngBytes) {
      return Error{"nbytes", "payload larger than " + std::to_string(kMaxPngBytes) + " bytes"};
    }
    return Reply::png_header(*seq, *nbytes);
  }
  return Error{"reply", "expected ok, error or png, got " + quoted(kind)};
}

std::string encode_fields(const std::vector<ReplyField>& fields) {
  std::string encoded;
  for (const ReplyField& field : fields) {
    encoded += " " + as_token(field.key, true) + "=" + as_token(field.value, false);
  }
  return encoded;
}

std::string encode_reply(const Reply& reply) {
  const std::string seq = std::to_string(reply.seq);
  switch (reply.kind) {
    case Reply::Kind::Ok:
      return "ok " + seq + encode_fields(reply.fields);
    case Reply::Kind::Error: {
      // The field is one token; '=' stays (it splits only ok fields), so a rejected "=v"
      // token is named as it was sent.
      const std::string field = as_token(reply.error.field, false);
      std::string line = "error " + seq + " " + (field.empty() ? "_" : field);
      if (!reply.error.message.empty()) line += " " + as_message(reply.error.message);
      return line;
    }
    case Reply::Kind::Png:
      return "png " + seq + " " + std::to_string(reply.png_bytes);
  }
  return "error " + seq + " reply unencodable reply";
}

}  // namespace hatchlight::control
