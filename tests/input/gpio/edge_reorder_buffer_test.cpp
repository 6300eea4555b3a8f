#include "gpio/edge_reorder_buffer.h"

#include <gtest/gtest.h>

namespace hatchlight::gpio {
namespace {

std::vector<std::int64_t> times(const std::vector<EdgeEvent>& events) {
  std::vector<std::int64_t> out;
  for (const EdgeEvent& e : events) out.push_back(e.t_ns);
  return out;
}

TEST(EdgeReorderBuffer, ReleasesSwappedEdgesInTimeOrder) {
  EdgeReorderBuffer buffer(50);
  EXPECT_TRUE(buffer.push({120, EncoderLine::b, Edge::falling}).empty());
  EXPECT_TRUE(buffer.push({100, EncoderLine::a, Edge::falling}).empty());
  EXPECT_EQ(times(buffer.push({300, EncoderLine::a, Edge::rising})),
            (std::vector<std::int64_t>{100, 120}));
  EXPECT_EQ(times(buffer.flush()), (std::vector<std::int64_t>{300}));
}

TEST(EdgeReorderBuffer, HoldsForTheWindowOnALiveClock) {
  EdgeReorderBuffer buffer(50);
  buffer.push({1000, EncoderLine::a, Edge::falling});
  EXPECT_TRUE(buffer.release_until(1049).empty());
  EXPECT_EQ(times(buffer.release_until(1050)), (std::vector<std::int64_t>{1000}));
}

TEST(EdgeReorderBuffer, EqualTimesKeepArrivalOrder) {
  EdgeReorderBuffer buffer(50);
  buffer.push({5, EncoderLine::a, Edge::falling});
  buffer.push({5, EncoderLine::b, Edge::falling});
  const auto released = buffer.push({100, EncoderLine::a, Edge::rising});
  ASSERT_EQ(released.size(), 2u);
  EXPECT_EQ(released[0].line, EncoderLine::a);
  EXPECT_EQ(released[1].line, EncoderLine::b);
}

TEST(EdgeReorderBuffer, AnEdgeLaterThanTheWindowComesAfterTheHeldOnes) {
  EdgeReorderBuffer buffer(50);
  buffer.push({1000, EncoderLine::a, Edge::falling});
  // A far timestamp releases what was held and is held itself ...
  EXPECT_EQ(times(buffer.push({9'000'000, EncoderLine::b, Edge::falling})),
            (std::vector<std::int64_t>{1000}));
  // ... and the next edge, far older, must not overtake it: arrival order is kept.
  EXPECT_EQ(times(buffer.push({1100, EncoderLine::a, Edge::rising})),
            (std::vector<std::int64_t>{9'000'000, 1100}));
  // The clock restarted from 1100, so near-coincident swaps after it are still put right.
  EXPECT_TRUE(buffer.push({1210, EncoderLine::b, Edge::rising}).empty());
  EXPECT_TRUE(buffer.push({1200, EncoderLine::a, Edge::falling}).empty());
  EXPECT_EQ(times(buffer.push({2000, EncoderLine::b, Edge::falling})),
            (std::vector<std::int64_t>{1200, 1210}));
}

}  // namespace
}  // namespace hatchlight::gpio
