#pragma once
// inputd.toml's [osc] section: show control over OSC 1.0 / UDP. Off unless enabled; listens on
// the loopback only and admits the loopback only unless told otherwise, since OSC has no
// authentication: whoever may send to the port may move the light.
//
//   [osc]
//   enabled = true
//   bind = "127.0.0.1"            # numeric IPv4 or IPv6 address to listen on ("0.0.0.0": all)
//   port = 9000
//   allow = ["127.0.0.1", "10.0.0.20"]   # senders admitted, numeric addresses
//
// Pure: reads a parsed TOML table; errors are SourceErrors naming file, line and osc.FIELD.
#include <cstddef>
#include <string>
#include <vector>

#include "control/util/toml_reader.h"

namespace hatchlight::osc {

// Senders on the allow-list: a show has a handful of control surfaces (a lighting desk,
// QLab, a tablet); 64 is far past that and keeps the per-sender buckets a short list. More:
// the field is refused.
inline constexpr std::size_t kMaxAllowedSenders = 64;

struct OscSettings {
  bool enabled = false;
  std::string bind = "127.0.0.1";
  int port = 9000;
  std::vector<std::string> allow = {"127.0.0.1"};  // as inet_ntop writes them
};

// `root` is the whole file's reader; an absent [osc] gives the defaults.
OscSettings read_osc_section(const util::TomlReader& root);

// The address as inet_ntop writes it ("::1", "10.0.0.20"; an IPv4-mapped IPv6 address as its
// IPv4 form), or empty when `text` is not a numeric IPv4 or IPv6 address.
std::string canonical_address(const std::string& text);

}  // namespace hatchlight::osc
