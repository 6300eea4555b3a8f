#include "encoder_trace_generator.h"

#include <algorithm>
#include <random>
#include <utility>

namespace hatchlight::gpio::testing {

namespace {

constexpr std::int64_t kSwapWindowNs = 50'000;
constexpr std::int64_t kBounceMarginNs = 60'000;  // keeps bursts out of the swap window

struct Transition {
  std::int64_t t_ns;
  EncoderLine line;
  bool new_level;
};

}  // namespace

GeneratedTrace generate_trace(const std::vector<int>& detent_directions,
                              const TraceOptions& options) {
  std::mt19937 random(options.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::int64_t spacing_ns =
      static_cast<std::int64_t>(1e9 / options.detents_per_second / options.transitions_per_detent);

  // The ideal motion: forward moves A when A == B, B otherwise; backward the opposite.
  std::vector<Transition> transitions;
  bool a = true;
  bool b = true;
  std::int64_t t = 1'000'000;
  for (const int direction : detent_directions) {
    for (int i = 0; i < options.transitions_per_detent; ++i) {
      const bool move_a = (a == b) == (direction > 0);
      bool& level = move_a ? a : b;
      level = !level;
      transitions.push_back({t, move_a ? EncoderLine::a : EncoderLine::b, level});
      const bool close = unit(random) < options.close_pair_probability;
      t += close ? 10'000 + static_cast<std::int64_t>(unit(random) * 35'000) : spacing_ns;
    }
  }

  GeneratedTrace trace;
  trace.transition_count = transitions.size();
  for (std::size_t i = 0; i < transitions.size(); ++i) {
    if (options.dropped_transitions.count(i) != 0) continue;
    const Transition& transition = transitions[i];
    const auto edge = [](bool level) { return level ? Edge::rising : Edge::falling; };
    trace.events.push_back({transition.t_ns, transition.line, edge(transition.new_level)});
    const std::int64_t gap =
        i + 1 < transitions.size() ? transitions[i + 1].t_ns - transition.t_ns : 10'000'000;
    const std::int64_t bounce_ns = std::min(options.max_bounce_ns, gap - kBounceMarginNs);
    if (bounce_ns <= 1000) continue;
    // An even number of extra toggles, so the line settles at its new level.
    const int toggles = 2 * (1 + static_cast<int>(unit(random) * 3));
    std::vector<std::int64_t> offsets;
    for (int k = 0; k < toggles; ++k)
      offsets.push_back(1 + static_cast<std::int64_t>(unit(random) * (bounce_ns - 1)));
    std::sort(offsets.begin(), offsets.end());
    for (int k = 0; k < toggles; ++k) {
      const bool level = k % 2 == 0 ? !transition.new_level : transition.new_level;
      trace.events.push_back({transition.t_ns + offsets[k], transition.line, edge(level)});
    }
    trace.bounce_edges += toggles;
  }

  if (options.swap_close_edges) {
    for (std::size_t k = 0; k + 1 < trace.events.size(); ++k) {
      EdgeEvent& first = trace.events[k];
      EdgeEvent& second = trace.events[k + 1];
      if (first.line != second.line && second.t_ns - first.t_ns < kSwapWindowNs) {
        std::swap(first, second);
        ++trace.swapped_pairs;
        ++k;
      }
    }
  }
  return trace;
}

}  // namespace hatchlight::gpio::testing
