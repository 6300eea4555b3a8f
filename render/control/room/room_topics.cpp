#include "control/room/room_topics.h"

#include <algorithm>

namespace hatchlight::control::room {

namespace {

bool name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
         c == '_' || c == '-';
}

}  // namespace

std::optional<Error> check_name(std::string_view field, std::string_view name) {
  if (name.empty()) return Error{std::string(field), "must not be empty"};
  if (name.size() > kMaxNameBytes || !std::all_of(name.begin(), name.end(), name_char)) {
    return Error{std::string(field), "must be 1 to 64 of A-Z a-z 0-9 . _ - (one topic level)"};
  }
  return std::nullopt;
}

std::optional<Error> check_prefix(std::string_view field, std::string_view prefix) {
  if (prefix.size() > kMaxPrefixBytes) {
    return Error{std::string(field), "longer than " + std::to_string(kMaxPrefixBytes) + " bytes"};
  }
  std::size_t start = 0;
  for (;;) {
    const std::size_t slash = prefix.find('/', start);
    const std::string_view level = prefix.substr(start, slash - start);
    if (check_name(field, level)) {
      return Error{std::string(field),
                   "expected topic levels of A-Z a-z 0-9 . _ - joined by '/', e.g. \"hatchlight\""};
    }
    if (slash == std::string_view::npos) return std::nullopt;
    start = slash + 1;
  }
}

std::string control_topic(std::string_view prefix, std::string_view exhibit) {
  return std::string(prefix) + "/" + std::string(exhibit) + "/control";
}

std::string status_filter(std::string_view prefix, std::string_view exhibit) {
  return std::string(prefix) + "/" + std::string(exhibit) + "/status/+";
}

std::string status_topic(std::string_view prefix, std::string_view exhibit,
                         std::string_view kiosk) {
  return std::string(prefix) + "/" + std::string(exhibit) + "/status/" + std::string(kiosk);
}

std::optional<std::string> kiosk_of_status_topic(std::string_view prefix, std::string_view exhibit,
                                                 std::string_view topic) {
  const std::string head = std::string(prefix) + "/" + std::string(exhibit) + "/status/";
  if (!topic.starts_with(head)) return std::nullopt;
  const std::string_view kiosk = topic.substr(head.size());
  if (check_name("kiosk", kiosk)) return std::nullopt;
  return std::string(kiosk);
}

}  // namespace hatchlight::control::room
