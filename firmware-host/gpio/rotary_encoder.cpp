#include "gpio/rotary_encoder.h"

namespace hatchlight::gpio {

RotaryEncoder::RotaryEncoder(const RotaryEncoderConfig& config, const LineLevels& initial)
    : reorder_(config.reorder_window_ns),
      a_(initial.a),
      b_(initial.b),
      decoder_(config.quadrature, quadrature_state(initial.a, initial.b)) {}

std::vector<EncoderStep> RotaryEncoder::on_edge(const EdgeEvent& event) {
  if (event.line == EncoderLine::sw) return {};
  return decode(reorder_.push(event));
}

std::vector<EncoderStep> RotaryEncoder::advance_to(std::int64_t now_ns) {
  return decode(reorder_.release_until(now_ns));
}

std::vector<EncoderStep> RotaryEncoder::flush() { return decode(reorder_.flush()); }

std::vector<EncoderStep> RotaryEncoder::decode(const std::vector<EdgeEvent>& ordered_edges) {
  std::vector<EncoderStep> steps;
  for (const EdgeEvent& edge : ordered_edges) {
    // The edge says which level the line now has; a repeated edge (its opposite was
    // missed) therefore changes nothing rather than inventing a transition.
    (edge.line == EncoderLine::a ? a_ : b_) = edge.edge == Edge::rising;
    if (const int direction = decoder_.update(quadrature_state(a_, b_)); direction != 0) {
      steps.push_back({edge.t_ns, direction});
    }
  }
  return steps;
}

std::vector<EncoderStep> decode_edges(const RotaryEncoderConfig& config, const LineLevels& initial,
                                      std::span<const EdgeEvent> events) {
  RotaryEncoder encoder(config, initial);
  std::vector<EncoderStep> steps;
  for (const EdgeEvent& event : events) {
    for (const EncoderStep& step : encoder.on_edge(event)) steps.push_back(step);
  }
  for (const EncoderStep& step : encoder.flush()) steps.push_back(step);
  return steps;
}

}  // namespace hatchlight::gpio
