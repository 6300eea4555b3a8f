#pragma once
// Pure quadrature state machine for a mechanical rotary encoder.
//
// The AB state is two bits, A the high one (0b10 = A high, B low). One detent is
// `transitions_per_detent` valid transitions:
//   4: a full quadrature cycle per detent; the detent is `rest_state` only.
//   2: half a cycle; detents at `rest_state` and its complement (00 and 11 by default).
//   1: every valid transition is a step; every state is a detent.
// A step is emitted only when the encoder arrives at a detent having moved a whole
// detent since the last one, so contact bounce (a line toggling back and forth)
// cancels out. A transition where both bits change is impossible in a real encoder:
// its direction is unknown, so the decoder emits nothing and re-synchronises at the
// next detent. Turning so that A changes first from the rest state counts +1.
#include <array>
#include <cstdint>

namespace hatchlight::gpio {

using QuadratureState = std::uint8_t;  // 0..3, bit 1 = A, bit 0 = B

struct QuadratureConfig {
  int transitions_per_detent = 4;     // 1, 2 or 4
  QuadratureState rest_state = 0b11;  // both lines high: switches open, pull-ups
};

// Throws std::invalid_argument for a K outside {1, 2, 4} or a rest state outside 0..3.
void validate(const QuadratureConfig& config);

class QuadratureDecoder {
 public:
  QuadratureDecoder(const QuadratureConfig& config, QuadratureState initial_state);

  // Feeds the new AB state; returns +1 or -1 when a detent step completes, else 0.
  int update(QuadratureState new_state);

  QuadratureState state() const { return state_; }

 private:
  // Per (previous, new) transition: +1, -1, 0 (no change) or kImpossible (both bits).
  static constexpr std::int8_t kImpossible = 2;
  std::array<std::int8_t, 16> transition_table_{};
  std::array<bool, 4> is_detent_{};
  int transitions_per_detent_;
  QuadratureState state_;
  int travel_since_detent_ = 0;  // signed valid transitions since the last detent
};

constexpr QuadratureState quadrature_state(bool a, bool b) {
  return static_cast<QuadratureState>((a ? 0b10 : 0) | (b ? 0b01 : 0));
}

}  // namespace hatchlight::gpio
