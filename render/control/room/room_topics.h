#pragma once
// MQTT topic names of a room of kiosks. One exhibit is one subtree under a configurable prefix:
//
//   <prefix>/<exhibit>/control          the room's control state (daemon publishes, kiosks
//   subscribe) <prefix>/<exhibit>/status/<kiosk>   one kiosk's health (that kiosk publishes; last
//   will: offline)
//
// Names are checked before they become topics, so a config value can never inject a wildcard
// (`+`, `#`) or an extra level into a topic an ACL was written for.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "control/util/result.h"

namespace hatchlight::control::room {

inline constexpr std::size_t kMaxNameBytes = 64;
inline constexpr std::size_t kMaxPrefixBytes = 128;

// An exhibit or kiosk name: 1..64 of [A-Za-z0-9._-]. The error's field is `field`.
std::optional<Error> check_name(std::string_view field, std::string_view name);
// A prefix: one or more names joined by '/', at most 128 bytes (e.g. "hatchlight",
// "museum/hatchlight").
std::optional<Error> check_prefix(std::string_view field, std::string_view prefix);

// The arguments must have passed the checks above.
std::string control_topic(std::string_view prefix, std::string_view exhibit);
std::string status_topic(std::string_view prefix, std::string_view exhibit, std::string_view kiosk);
// Subscription filter matching every kiosk's status topic of the exhibit.
std::string status_filter(std::string_view prefix, std::string_view exhibit);
// The kiosk name of a topic that status_filter() matches; nullopt for any other topic.
std::optional<std::string> kiosk_of_status_topic(std::string_view prefix, std::string_view exhibit,
                                                 std::string_view topic);

}  // namespace hatchlight::control::room
