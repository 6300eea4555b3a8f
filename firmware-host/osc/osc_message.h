#pragma once
// One OSC 1.0 message as plain values: its address and typed arguments, the types liblo
// decodes that a control value can come from ('i', 'h', 'f', 'd', 's', 'T', 'F'). The wire
// format is liblo's (osc_datagram.h); everything that reads a message works on this. Pure.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace hatchlight::osc {

// int32 'i', int64 'h', float32 'f', float64 'd', string 's', true 'T' / false 'F'.
using OscArgument = std::variant<std::int32_t, std::int64_t, float, double, std::string, bool>;

struct OscMessage {
  std::string address;  // "/hatchlight/light/azimuth"
  std::vector<OscArgument> arguments = {};
  bool operator==(const OscMessage&) const = default;
};

// The argument's OSC type tag: 'i', 'h', 'f', 'd', 's', 'T' or 'F'.
char type_tag(const OscArgument& argument);

}  // namespace hatchlight::osc
