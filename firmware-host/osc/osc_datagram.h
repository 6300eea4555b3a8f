#pragma once
// OSC 1.0 datagrams to and from OscMessage, through liblo (lo_message_deserialise,
// lo_message_serialise). The daemon's socket and the fuzz target decode through this one
// function, so what the fuzzer reaches is what a sender reaches. Backend: the only file that
// includes liblo.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "control/util/result.h"
#include "osc/osc_message.h"

namespace hatchlight::osc {

// OSC messages here are an address and a few arguments (well under 200 bytes); 4 KiB is the
// longest a sane one gets (a set of every key with long enum names fits ten times). A larger
// datagram is refused undecoded.
inline constexpr std::size_t kMaxOscDatagramBytes = 4096;

// One message; errors have field "datagram" (too large, a bundle, not OSC 1.0) or "argument N"
// (a type this daemon takes no value from: blobs, MIDI, timetags, nil, ...).
control::Result<OscMessage> decode_datagram(std::span<const std::uint8_t> bytes);

std::vector<std::uint8_t> encode_datagram(const OscMessage& message);

}  // namespace hatchlight::osc
