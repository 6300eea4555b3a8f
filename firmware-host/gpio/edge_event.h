#pragma once
// The plain values a GPIO backend or a trace file hands to the pure decoders.
#include <cstdint>

namespace hatchlight::gpio {

enum class EncoderLine { a, b, sw };
enum class Edge { rising, falling };

struct EdgeEvent {
  std::int64_t t_ns = 0;  // monotonic time of the edge
  EncoderLine line = EncoderLine::a;
  Edge edge = Edge::rising;
};

// Electrical levels (true = high). Pull-ups make "all high" the idle state.
struct LineLevels {
  bool a = true;
  bool b = true;
  bool sw = true;
};

}  // namespace hatchlight::gpio
