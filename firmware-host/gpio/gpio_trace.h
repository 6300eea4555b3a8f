#pragma once
// Text traces of encoder edges, for replay and tests. One event a line:
//   <t_ns> <A|B|SW> <rising|falling>
// `#` starts a comment anywhere on a line. An optional `init A=<0|1> B=<0|1> SW=<0|1>`
// line (any subset, before the first event, at most one) sets the start levels; the default is
// all 1. Each line's (A, B, SW) edges are in time order, as the kernel queues them: edges of
// different lines may be written slightly out of order (the decoder's reorder window restores
// it), but an edge earlier than the one before it on its own line means a timestamp is wrong,
// and which one cannot be told, so the trace is refused there.
#include <cstddef>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gpio/edge_event.h"

namespace hatchlight::gpio {

struct GpioTrace {
  LineLevels initial;
  std::vector<EdgeEvent> events;  // in file order, never sorted
};

// Message: "<source>:<line>: <field>: <what is wrong>".
class GpioTraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Seven hours of a knob turned steadily at 40 edges a second; 16 bytes each in memory, 16 MB
// at the cap. Past it the trace is refused at the first line over.
inline constexpr std::size_t kMaxGpioTraceEvents = 1'000'000;
// About 25 bytes a line: room for kMaxGpioTraceEvents lines and comments. A bigger file is
// refused unread (replay-gpio).
inline constexpr std::size_t kMaxGpioTraceBytes = 32'000'000;

GpioTrace parse_gpio_trace(std::istream& in, const std::string& source_name);

}  // namespace hatchlight::gpio
