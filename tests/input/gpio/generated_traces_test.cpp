// The decoder on generated traces: steps must come out exactly wherever the trace is
// decodable, and a dropped edge may only cost a bounded number of steps.
#include <gtest/gtest.h>

#include <numeric>
#include <random>

#include "encoder_trace_generator.h"
#include "gpio/rotary_encoder.h"

namespace hatchlight::gpio {
namespace {

using testing::generate_trace;
using testing::GeneratedTrace;
using testing::TraceOptions;

std::vector<int> random_directions(std::size_t count, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<int> directions;
  // Runs of turns in one direction, as a hand turns a knob.
  while (directions.size() < count) {
    const int direction = random() % 2 == 0 ? 1 : -1;
    const std::size_t run = 1 + random() % 12;
    for (std::size_t i = 0; i < run && directions.size() < count; ++i)
      directions.push_back(direction);
  }
  return directions;
}

std::vector<int> decoded_directions(const GeneratedTrace& trace, int k,
                                    std::int64_t reorder_window_ns = 50'000) {
  RotaryEncoderConfig config;
  config.quadrature.transitions_per_detent = k;
  config.reorder_window_ns = reorder_window_ns;
  std::vector<int> directions;
  for (const EncoderStep& step : decode_edges(config, trace.initial, trace.events))
    directions.push_back(step.direction);
  return directions;
}

int net(const std::vector<int>& directions) {
  return std::accumulate(directions.begin(), directions.end(), 0);
}

class GeneratedTraces : public ::testing::TestWithParam<int> {};

TEST_P(GeneratedTraces, IdealDetentsDecodeExactly) {
  const int k = GetParam();
  const auto expected = random_directions(300, 11);
  TraceOptions options;
  options.transitions_per_detent = k;
  EXPECT_EQ(decoded_directions(generate_trace(expected, options), k), expected);
}

TEST_P(GeneratedTraces, SwappedNearCoincidentEdgesDecodeExactly) {
  const int k = GetParam();
  const auto expected = random_directions(300, 12);
  TraceOptions options;
  options.transitions_per_detent = k;
  options.close_pair_probability = 0.3;
  options.swap_close_edges = true;
  const GeneratedTrace trace = generate_trace(expected, options);
  ASSERT_GT(trace.swapped_pairs, 20u);
  EXPECT_EQ(decoded_directions(trace, k), expected);
}

TEST_P(GeneratedTraces, FastTurnsWithBounceAndSwapsDecodeExactly) {
  const int k = GetParam();
  for (const double speed : {400.0, 700.0, 1000.0}) {
    const auto expected = random_directions(400, 13);
    TraceOptions options;
    options.transitions_per_detent = k;
    options.detents_per_second = speed;
    options.max_bounce_ns = 2'000'000;
    options.close_pair_probability = 0.1;
    options.swap_close_edges = true;
    const GeneratedTrace trace = generate_trace(expected, options);
    const auto decoded = decoded_directions(trace, k);
    if (k == 1 && trace.bounce_edges > 0) {
      // K = 1 means every transition is a step, so bounce shows as cancelling pairs.
      EXPECT_EQ(net(decoded), net(expected)) << speed << " detents/s";
    } else {
      EXPECT_EQ(decoded, expected) << speed << " detents/s";
    }
  }
}

TEST(GeneratedTraces, SwappedEdgesNeedTheReorderWindow) {
  // The same trace decoded strictly in file order loses detents: the window is what copes.
  const auto expected = random_directions(300, 14);
  TraceOptions options;
  options.close_pair_probability = 0.3;
  options.swap_close_edges = true;
  EXPECT_NE(decoded_directions(generate_trace(expected, options), 4, 0), expected);
}

TEST(GeneratedTraces, BounceBurstsUpTo2msCancelAtK4AndK2) {
  for (const int k : {2, 4}) {
    const auto expected = random_directions(300, 15);
    TraceOptions options;
    options.transitions_per_detent = k;
    options.detents_per_second = 5.0;  // slow enough for full 2 ms bursts
    options.max_bounce_ns = 2'000'000;
    const GeneratedTrace trace = generate_trace(expected, options);
    ASSERT_GT(trace.bounce_edges, 300u);
    EXPECT_EQ(decoded_directions(trace, k), expected) << "K=" << k;
  }
}

TEST(GeneratedTraces, BounceAtK1CancelsInTheTotal) {
  const auto expected = random_directions(300, 16);
  TraceOptions options;
  options.transitions_per_detent = 1;
  options.detents_per_second = 5.0;
  options.max_bounce_ns = 2'000'000;
  const auto decoded = decoded_directions(generate_trace(expected, options), 1);
  EXPECT_EQ(net(decoded), net(expected));
  EXPECT_GT(decoded.size(),
            expected.size());  // the pairs are there: K=1 has no detent to filter them
}

// A dropped edge desynchronises at most one quadrature cycle: one detent at K=4, two
// at K=2, four steps at K=1 (net). At K=4 no step ever goes the wrong way; at K=2 the
// bounce of a line whose level was missed can add a wrong step, within the bound.
struct DropBound {
  int k;
  int max_lost;
};

class DroppedEdges : public ::testing::TestWithParam<DropBound> {};

TEST_P(DroppedEdges, CostAtMostOneQuadratureCycle) {
  const auto [k, max_lost] = GetParam();
  constexpr int kDetents = 40;
  for (const int direction : {+1, -1}) {
    for (std::size_t dropped = 0; dropped < static_cast<std::size_t>(kDetents * k); ++dropped) {
      TraceOptions options;
      options.transitions_per_detent = k;
      options.max_bounce_ns = 1'000'000;
      options.dropped_transitions = {dropped};
      const auto decoded =
          decoded_directions(generate_trace(std::vector<int>(kDetents, direction), options), k);
      const int lost = kDetents - direction * net(decoded);
      EXPECT_GE(lost, 0) << "K=" << k << " dropped " << dropped;
      EXPECT_LE(lost, max_lost) << "K=" << k << " dropped " << dropped;
      if (k == 4) {
        for (const int step : decoded)
          EXPECT_EQ(step, direction) << "K=" << k << " dropped " << dropped;
      }
    }
  }
}

TEST(DroppedEdges, ManySpacedDropsEachCostAtMostOneDetentAtK4) {
  constexpr int kDetents = 200;
  TraceOptions options;
  for (std::size_t i = 5; i < kDetents * 4; i += 37) options.dropped_transitions.insert(i);
  const auto decoded =
      decoded_directions(generate_trace(std::vector<int>(kDetents, +1), options), 4);
  EXPECT_GE(net(decoded), kDetents - static_cast<int>(options.dropped_transitions.size()));
  EXPECT_LT(net(decoded), kDetents);
}

// One timestamp far off, ahead or behind (a glitched clock, a hand-edited trace): the edges
// around it keep their arrival order, so no step is lost and the edges after it are still
// reordered. Before, a far-ahead edge was held back until the end and every later edge
// overtook it, which cost a detent and switched the reorder window off for the rest.
TEST_P(GeneratedTraces, OneFarTimestampLosesNoStep) {
  const int k = GetParam();
  const auto expected = random_directions(300, 17);
  TraceOptions options;
  options.transitions_per_detent = k;
  const GeneratedTrace clean = generate_trace(expected, options);
  for (const std::int64_t far_ns : {std::int64_t{1} << 60, std::int64_t{0}}) {
    for (const std::size_t outlier :
         {std::size_t{1}, clean.events.size() / 2, clean.events.size() - 2}) {
      GeneratedTrace trace = clean;
      trace.events[outlier].t_ns = far_ns;
      EXPECT_EQ(decoded_directions(trace, k), expected)
          << "K=" << k << " edge " << outlier << " at " << far_ns;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(K, GeneratedTraces, ::testing::Values(1, 2, 4));
INSTANTIATE_TEST_SUITE_P(K, DroppedEdges,
                         ::testing::Values(DropBound{4, 1}, DropBound{2, 2}, DropBound{1, 4}));

}  // namespace
}  // namespace hatchlight::gpio
