#include "control/assignment.h"

namespace hatchlight::control {

Result<Assignment> parse_assignment(std::string_view token) {
  const std::size_t equals = token.find('=');
  if (equals == std::string_view::npos) {
    return Error{std::string(token.substr(0, kQuotedTokenMaxBytes)), "expected key=value"};
  }
  const std::string_view key = token.substr(0, equals);
  const KeySpec* spec = find_key(key);
  if (!spec) {
    return Error{std::string(key.substr(0, kQuotedTokenMaxBytes)), "unknown key"};
  }
  Result<Value> value = parse_value(*spec, token.substr(equals + 1));
  if (!value) return value.error();
  return Assignment{std::string(key), std::move(value).value()};
}

std::string encode_assignment(const Assignment& assignment) {
  return assignment.key + "=" + format_value(assignment.value);
}

std::string encode_update(const Update& update) {
  std::string text;
  for (const Assignment& assignment : update) {
    if (!text.empty()) text += ' ';
    text += encode_assignment(assignment);
  }
  return text;
}

}  // namespace hatchlight::control
