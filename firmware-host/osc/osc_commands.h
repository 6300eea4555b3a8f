#pragma once
// What an OSC message asks of the daemon, checked against the control vocabulary exactly as
// the socket checks a `set`:
//
//   /hatchlight/set KEY VALUE [KEY VALUE ...]  set keys (all or none, like the socket's set)
//   /hatchlight/light/azimuth VALUE             set one key: the address is the key, '.' as '/'
//   /hatchlight/get KEY                         answered /hatchlight/value KEY VALUE
//   /hatchlight/status                          answered /hatchlight/status "NAME=VALUE" ...
//
// A value is taken from the OSC type that can carry it without loss: a float key from i, h, f
// or d; an int key from i, h, or an f or d holding a whole number; a bool key from T, F, or an
// i or h of 0 or 1; an enum key from s. Then its range or choices are checked by the vocabulary
// (control::check_value), so an OSC value and a socket value are refused for the same reasons,
// in the same words. Pure: no sockets.
#include <string>
#include <string_view>
#include <variant>

#include "control/assignment.h"
#include "control/util/result.h"
#include "control/vocabulary.h"
#include "osc/osc_message.h"

namespace hatchlight::osc {

inline constexpr std::string_view kAddressPrefix = "/hatchlight/";
inline constexpr std::string_view kSetAddress = "/hatchlight/set";
inline constexpr std::string_view kGetAddress = "/hatchlight/get";
inline constexpr std::string_view kStatusAddress = "/hatchlight/status";
// Replies, sent to the asking sender.
inline constexpr std::string_view kValueAddress = "/hatchlight/value";
inline constexpr std::string_view kErrorAddress = "/hatchlight/error";

struct SetCommand {
  control::Update update;
};
struct GetCommand {
  const control::KeySpec* spec;
};
struct StatusCommand {};

using OscCommand = std::variant<SetCommand, GetCommand, StatusCommand>;

// The command `message` asks for, or why it is refused: the error's field is the key
// ("light.azimuth"), or "address" or "argument N" (1-based) when there is no key to blame.
control::Result<OscCommand> interpret(const OscMessage& message);

// `value` as an OSC argument of `spec`'s type: f, i, T/F or s.
OscArgument to_argument(const control::KeySpec& spec, const control::Value& value);

// `text` with bytes outside printable ASCII as \xNN, cut to a log line's worth.
std::string printable(std::string_view text);

// "osc: 127.0.0.1:57120 /hatchlight/light/azimuth: light.azimuth: out of range [0, 360): 400"
std::string describe_rejection(std::string_view sender, std::string_view address,
                               const control::Error& error);

}  // namespace hatchlight::osc
