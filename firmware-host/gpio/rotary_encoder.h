#pragma once
// Turns A/B edge events into detent steps: restores the edges' time order, keeps the
// line levels and feeds the quadrature decoder. Shared by the live GPIO backend and
// trace replay.
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "gpio/edge_event.h"
#include "gpio/edge_reorder_buffer.h"
#include "gpio/quadrature_decoder.h"

namespace hatchlight::gpio {

struct RotaryEncoderConfig {
  QuadratureConfig quadrature;
  // Edges closer than this may arrive swapped; a step is reported this much later.
  std::int64_t reorder_window_ns = 50'000;
};

struct EncoderStep {
  std::int64_t t_ns = 0;  // time of the edge that completed the detent
  int direction = 0;      // +1 or -1
  bool operator==(const EncoderStep&) const = default;
};

class RotaryEncoder {
 public:
  RotaryEncoder(const RotaryEncoderConfig& config, const LineLevels& initial);

  // An edge on A or B; the push switch (SW) is not the encoder's concern and is ignored.
  std::vector<EncoderStep> on_edge(const EdgeEvent& event);
  // Live use: decodes the edges the reorder window no longer holds back by now_ns.
  std::vector<EncoderStep> advance_to(std::int64_t now_ns);
  // When advance_to() next has held edges to decode, if any.
  std::optional<std::int64_t> next_deadline_ns() const { return reorder_.next_release_ns(); }
  // End of input: decodes every held edge.
  std::vector<EncoderStep> flush();

 private:
  std::vector<EncoderStep> decode(const std::vector<EdgeEvent>& ordered_edges);

  EdgeReorderBuffer reorder_;
  bool a_;
  bool b_;
  QuadratureDecoder decoder_;
};

// Every step a sequence of edges produces, in order (for replay and tests).
std::vector<EncoderStep> decode_edges(const RotaryEncoderConfig& config, const LineLevels& initial,
                                      std::span<const EdgeEvent> events);

}  // namespace hatchlight::gpio
