#pragma once
// Payloads of the room's MQTT messages. Pure text in, struct or Error out.
//
// Control (topic <prefix>/<exhibit>/control, QoS 1, retained): one line,
//
//   origin=<name> session=<16 hex digits> hatchlight/1 <seq> <t_ns> set k=v [k=v ...]
//
// i.e. who sent it and which run of that sender, then exactly a `hatchlight/1` set request
// as on the control socket, parsed by the same parse_request(): same keys, same types and
// ranges, same all-or-nothing rule. A payload that would be rejected on the socket is rejected
// here with the same field and message. seq increases within one session; t_ns is the sender's
// CLOCK_MONOTONIC (meaningful on the sender's machine only).
//
// A set may carry `scene=NAME` as on the socket, but a name only, never a path: anyone allowed
// to publish on the broker is another machine, and a path would let it make every kiosk open a
// file of its choosing; a name stays under the config/scenes/ the installation ships. (The
// socket's peers are local users the peer policy trusts, so they may give a path.)
//
// Status (topic <prefix>/<exhibit>/status/<kiosk>, retained): one line of key=value tokens,
// `state=online` or `state=offline` first, e.g. "state=online fps=30 technique=pcf ...".
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "control/protocol.h"
#include "control/util/result.h"

namespace hatchlight::control::room {

// Larger payloads are rejected unread (the socket's line limit plus the origin header).
inline constexpr std::size_t kMaxControlPayloadBytes = kMaxLineBytes + 128;
inline constexpr std::size_t kMaxStatusPayloadBytes = 4096;

struct ControlMessage {
  std::string origin;         // the sender's configured name, a topic-level name
  std::uint64_t session = 0;  // random per run of the sender: seq restarts with a new session
  Request request;            // a Set request
  bool operator==(const ControlMessage&) const = default;
};

// A new random session for a sender's run (its seq starts again at 1).
std::uint64_t random_session();

std::string encode_control_payload(const ControlMessage& message);
// Errors name the field: payload, origin, session, or the request's own field (version, seq,
// t_ns, command, a key ...).
Result<ControlMessage> parse_control_payload(std::string_view payload);

struct KioskStatus {
  bool online = false;
  std::vector<ReplyField> fields;  // without `state`
  bool operator==(const KioskStatus&) const = default;
};

// Field keys and values become tokens: spaces, '=' in keys and control characters become '_'
// (an empty key too); parse_status_payload(encode_status_payload(s)) == s for every parsed s.
std::string encode_status_payload(const KioskStatus& status);
Result<KioskStatus> parse_status_payload(std::string_view payload);

}  // namespace hatchlight::control::room
