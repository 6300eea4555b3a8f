#include "gpio/quadrature_decoder.h"

#include <stdexcept>
#include <string>

namespace hatchlight::gpio {

namespace {
constexpr QuadratureState kA = 0b10;
constexpr QuadratureState kB = 0b01;
}  // namespace

void validate(const QuadratureConfig& config) {
  const int k = config.transitions_per_detent;
  if (k != 1 && k != 2 && k != 4) {
    throw std::invalid_argument("steps per detent must be 1, 2 or 4, got " + std::to_string(k));
  }
  if (config.rest_state > 0b11) {
    throw std::invalid_argument("rest state must be 0..3, got " +
                                std::to_string(config.rest_state));
  }
}

QuadratureDecoder::QuadratureDecoder(const QuadratureConfig& config, QuadratureState initial_state)
    : transitions_per_detent_(config.transitions_per_detent), state_(initial_state & 0b11) {
  validate(config);
  // The forward (+1) cycle starts at rest with A changing first, then B, A, B.
  std::array<QuadratureState, 4> forward_cycle{};
  forward_cycle[0] = config.rest_state;
  for (int i = 1; i < 4; ++i) {
    forward_cycle[i] = forward_cycle[i - 1] ^ (i % 2 == 1 ? kA : kB);
  }
  transition_table_.fill(kImpossible);
  for (int i = 0; i < 4; ++i) {
    const QuadratureState from = forward_cycle[i];
    transition_table_[from * 4 + from] = 0;
    transition_table_[from * 4 + forward_cycle[(i + 1) % 4]] = +1;
    transition_table_[from * 4 + forward_cycle[(i + 3) % 4]] = -1;
  }
  // Detents are every (4/K)-th state of the cycle, starting at rest.
  for (int i = 0; i < 4; i += transitions_per_detent_) {
    is_detent_[forward_cycle[i]] = true;
  }
}

int QuadratureDecoder::update(QuadratureState new_state) {
  new_state &= 0b11;
  const std::int8_t direction = transition_table_[state_ * 4 + new_state];
  state_ = new_state;
  if (direction == kImpossible) {
    // A lost transition: the travel so far cannot be trusted, so this detent is given up.
    travel_since_detent_ = 0;
    return 0;
  }
  travel_since_detent_ += direction;
  if (direction == 0 || !is_detent_[new_state]) {
    return 0;
  }
  // Between two detent visits the encoder either came back (travel 0) or moved one
  // whole detent (travel ±K); after a resync the travel is short of K and is dropped.
  const int travel = travel_since_detent_;
  travel_since_detent_ = 0;
  if (travel >= transitions_per_detent_) return +1;
  if (travel <= -transitions_per_detent_) return -1;
  return 0;
}

}  // namespace hatchlight::gpio
