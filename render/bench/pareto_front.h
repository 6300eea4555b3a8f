#pragma once
// The Pareto front of (time, error) points: those no other point beats on both. Pure.
#include <span>
#include <vector>

namespace hatchlight::bench {

struct CostPoint {
  double ms = 0.0;
  double error = 0.0;
};

// true for each point on the front: no other point is at most as slow and as wrong and
// strictly better in one. Equal points are all on it.
std::vector<bool> pareto_front(std::span<const CostPoint> points);

}  // namespace hatchlight::bench
