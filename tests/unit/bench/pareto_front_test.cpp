#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "bench/pareto_front.h"

namespace hatchlight::bench {
namespace {

TEST(ParetoFront, KeepsOnlyUndominatedPoints) {
  const std::vector<CostPoint> points = {
      {10, 5}, {20, 2}, {30, 1}, {25, 3} /* beaten by (20, 2) */, {40, 1} /* by (30, 1) */};
  EXPECT_EQ(pareto_front(points), (std::vector<bool>{true, true, true, false, false}));
}

TEST(ParetoFront, EqualPointsAreAllOnIt) {
  const std::vector<CostPoint> points = {{1, 1}, {1, 1}, {2, 2}};
  EXPECT_EQ(pareto_front(points), (std::vector<bool>{true, true, false}));
}

TEST(ParetoFront, RandomCloudsMatchTheDefinition) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(0.0, 100.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<CostPoint> points(30);
    for (CostPoint& p : points) p = {value(random), value(random)};
    const std::vector<bool> front = pareto_front(points);
    for (size_t i = 0; i < points.size(); ++i) {
      bool dominated = false;
      for (const CostPoint& q : points) {
        dominated = dominated || (q.ms <= points[i].ms && q.error <= points[i].error &&
                                  (q.ms < points[i].ms || q.error < points[i].error));
      }
      EXPECT_EQ(front[i], !dominated) << i;
    }
  }
}

}  // namespace
}  // namespace hatchlight::bench
