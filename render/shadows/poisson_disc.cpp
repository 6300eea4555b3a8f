#include "shadows/poisson_disc.h"

#include <cmath>
#include <limits>
#include <random>

namespace hatchlight::shadows {

std::vector<glm::vec2> poisson_disc(int count, uint32_t seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  std::vector<glm::vec2> points;
  constexpr int kCandidates = 32;
  while (int(points.size()) < count) {
    glm::vec2 best(0.0f);
    float best_distance = -1.0f;
    for (int c = 0; c < kCandidates; ++c) {
      glm::vec2 candidate(unit(random), unit(random));
      if (glm::dot(candidate, candidate) > 1.0f) continue;
      float nearest = std::numeric_limits<float>::max();
      for (const glm::vec2& p : points) nearest = std::min(nearest, glm::distance(p, candidate));
      if (nearest > best_distance) {
        best_distance = nearest;
        best = candidate;
      }
    }
    if (best_distance >= 0.0f) points.push_back(best);
  }
  return points;
}

}  // namespace hatchlight::shadows
