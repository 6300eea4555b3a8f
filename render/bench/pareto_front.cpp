#include "bench/pareto_front.h"

namespace hatchlight::bench {

std::vector<bool> pareto_front(std::span<const CostPoint> points) {
  std::vector<bool> front(points.size(), true);
  // Quadratic, for a sweep of tens of rows.
  for (size_t i = 0; i < points.size(); ++i) {
    for (size_t j = 0; j < points.size() && front[i]; ++j) {
      const CostPoint &a = points[i], &b = points[j];
      const bool dominates =
          b.ms <= a.ms && b.error <= a.error && (b.ms < a.ms || b.error < a.error);
      if (dominates) front[i] = false;
    }
  }
  return front;
}

}  // namespace hatchlight::bench
