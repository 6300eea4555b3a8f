#pragma once
// Generates encoder edge traces with known detent motion, for the decoder tests:
// ideal quadrature, contact bounce bursts, near-coincident A/B edges written in
// swapped order, dropped edges and fast turns.
#include <cstdint>
#include <set>
#include <vector>

#include "gpio/edge_event.h"

namespace hatchlight::gpio::testing {

struct TraceOptions {
  int transitions_per_detent = 4;
  double detents_per_second = 20.0;
  // Each edge bounces for up to this long, clipped so the burst is over well before
  // the other line's next transition (overlapping bounce is not decodable by edges).
  std::int64_t max_bounce_ns = 0;
  // Chance that a transition follows the previous one within 10-45 µs (poor phase).
  double close_pair_probability = 0.0;
  // Write A/B edges closer than 50 µs in swapped order (their timestamps stay true).
  bool swap_close_edges = false;
  std::set<std::size_t> dropped_transitions;  // indices into all transitions of the trace
  unsigned seed = 1;
};

struct GeneratedTrace {
  LineLevels initial;
  std::vector<EdgeEvent> events;
  std::size_t transition_count = 0;
  std::size_t swapped_pairs = 0;
  std::size_t bounce_edges = 0;
};

// `detent_directions`: +1 or -1 per detent, turned from the rest state 11.
GeneratedTrace generate_trace(const std::vector<int>& detent_directions,
                              const TraceOptions& options);

}  // namespace hatchlight::gpio::testing
