#pragma once
// The control wire protocol `hatchlight/1`: one request per line, one reply per request.
// Parsing and encoding are pure (string in, struct or Error out) and inverse to each other:
// parse_request(encode_request(r)) == r for every valid r, and likewise for replies.
//
//   request:  hatchlight/1 <seq> <t_ns> set [scene=NAME|PATH] k=v [k=v ...]
//             hatchlight/1 <seq> <t_ns> get k [k ...]
//             hatchlight/1 <seq> <t_ns> status
//             hatchlight/1 <seq> <t_ns> screenshot
//             hatchlight/1 <seq> <t_ns> devices [name=connected|absent[:why] ...]
//   reply:    ok <seq> [k=v ...]
//             error <seq> <field> <message>
//             png <seq> <nbytes>        followed by exactly nbytes of PNG data
//   notice:   ok 0 power=on|off         unasked, to the clients that sent `devices`
//
// set scene=NAME|PATH: shows another scene (control/scene_reference.h); it loads beside the
// shown one, and the reply comes once it is shown (`ok <seq> scene=NAME`) or failed to load
// (`error <seq> scene <why>`, the shown scene stays). The set's other pairs apply at once.
// devices: the sender's configured input devices and whether each is open now, the whole list
// each time (it replaces what that connection said before); `ctl status` shows them. An absent
// device may say why after a ':', escaped (control/text_escape.h): `camera.flashlight=absent:
// camera%20plugin%20...`; a renderer older than that rejects the report, and the daemon sends
// it again without (inputd/input_daemon.cpp). Its reply
// carries `power=on|off`, the renderer's display (off in closed hours), and a change of it is
// sent at once as the notice above, so an input daemon knows when to stay quiet.
// seq: uint64 chosen by the client, echoed in the reply. t_ns: CLOCK_MONOTONIC nanoseconds of
// the input that caused the request (0 when none), so latency can be measured end to end.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "control/assignment.h"
#include "control/util/result.h"

namespace hatchlight::control {

inline constexpr std::string_view kProtocolVersion = "hatchlight/1";
// Longest line either side accepts, terminating '\n' included.
inline constexpr std::size_t kMaxLineBytes = 4096;
// Largest screenshot a client accepts.
inline constexpr std::uint64_t kMaxPngBytes = 64ull << 20;

enum class Command { Set, Get, Status, Screenshot, Devices };
std::string_view command_name(Command command);

// One input device as its daemon sees it. Names are tokens of [A-Za-z0-9._-], at most 64 bytes.
struct DevicePresence {
  std::string name;
  bool connected = false;
  // Why an absent device is absent, as its daemon says ("camera plugin PATH: not installed");
  // empty when connected or not known. At most kMaxAbsentReasonBytes (a longer one is cut).
  std::string absent_reason = {};
  bool operator==(const DevicePresence&) const = default;
};
inline constexpr std::size_t kMaxDeviceNameBytes = 64;
inline constexpr std::size_t kMaxAbsentReasonBytes = 256;

struct Request {
  std::uint64_t seq = 0;
  std::uint64_t t_ns = 0;
  Command command = Command::Status;
  Update assignments = {};                   // Set: validated against the vocabulary, no key twice
  std::optional<std::string> scene = {};     // Set: scene=NAME|PATH, checked as a reference
  std::vector<std::string> keys = {};        // Get: vocabulary keys
  std::vector<DevicePresence> devices = {};  // Devices: no name twice
  bool operator==(const Request&) const = default;
};

// A rejected request line. seq is the request's when it could be read, else 0, so that the
// error reply can still be matched by the client.
struct RequestError {
  std::uint64_t seq = 0;
  Error error = {};
};

// `line` excludes the '\n'. Rejects: over-long, non-printable bytes, wrong version, bad
// seq/t_ns, unknown command, missing or extra arguments, unknown key, wrong type, out of
// range, NaN/Inf, duplicate key.
Result<Request, RequestError> parse_request(std::string_view line);
// Without the trailing '\n'.
std::string encode_request(const Request& request);

// The pairs of a set as a Set request (seq and t_ns 0): the same checks as parse_request, for
// command lines (`hatchlight ctl set`, `ctl room set`).
Result<Request> parse_set_arguments(std::span<const std::string_view> pairs);

struct ReplyField {
  std::string key;
  std::string value;
  bool operator==(const ReplyField&) const = default;
};

struct Reply {
  enum class Kind { Ok, Error, Png };
  Kind kind = Kind::Ok;
  std::uint64_t seq = 0;
  std::vector<ReplyField> fields = {};  // Ok: e.g. the values asked for by get, or status facts
  Error error = {};                     // Error: the offending field and a human message
  std::uint64_t png_bytes = 0;          // Png: size of the payload that follows the header line

  static Reply ok(std::uint64_t seq, std::vector<ReplyField> fields = {});
  static Reply failure(std::uint64_t seq, Error error);
  static Reply png_header(std::uint64_t seq, std::uint64_t nbytes);
  bool operator==(const Reply&) const = default;
};

// Reply fields from assignments, values in canonical form (for answering get).
std::vector<ReplyField> to_fields(const Update& update);

// " k=v k=v ...", as an ok reply carries them (tokens made safe as encode_reply says); also
// the status payload of a room of kiosks.
std::string encode_fields(const std::vector<ReplyField>& fields);

// `line` excludes the '\n'.
Result<Reply> parse_reply(std::string_view line);
// Without the trailing '\n'. Field keys/values and the error field are tokens: any space or
// control character in them is replaced by '_'; control characters in a message become ' '.
std::string encode_reply(const Reply& reply);

}  // namespace hatchlight::control
