// The BVH answers exactly what testing every triangle answers: same nearest triangle and
// distance, same any-hit verdict, on random triangle soups.
#include <gtest/gtest.h>

#include <random>

#include "reference/bvh.h"
#include "reference/ray_triangle.h"

namespace hatchlight::reference {
namespace {

Hit brute_force_closest(const std::vector<Triangle>& triangles, const Ray& ray) {
  const RayShear shear(ray);
  Hit best;
  for (uint32_t i = 0; i < triangles.size(); ++i) {
    std::optional<Hit> hit = shear.intersect(triangles[i]);
    if (hit && hit->t < best.t) {
      best = *hit;
      best.triangle = i;
    }
  }
  return best;
}

struct Soup {
  std::vector<Triangle> triangles;
  std::vector<Ray> rays;
};

// Triangles of mixed sizes in a 10 m cube; rays from anywhere in a 14 m cube, some of them
// short segments so t_max matters.
Soup random_soup(uint32_t seed, int triangle_count, int ray_count) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> position(-5.0f, 5.0f), unit(-1.0f, 1.0f), size(0.01f, 2.0f),
      origin(-7.0f, 7.0f), length(0.5f, 20.0f);
  Soup soup;
  for (int i = 0; i < triangle_count; ++i) {
    const glm::vec3 centre(position(random), position(random), position(random));
    const float extent = size(random);
    const auto corner = [&] {
      return centre + extent * glm::vec3(unit(random), unit(random), unit(random));
    };
    soup.triangles.push_back({corner(), corner(), corner()});
  }
  for (int i = 0; i < ray_count; ++i) {
    Ray ray;
    ray.origin = glm::vec3(origin(random), origin(random), origin(random));
    ray.direction = glm::vec3(unit(random), unit(random), unit(random));
    if (i % 3 == 0) ray.t_max = length(random) / glm::length(ray.direction);
    // Some rays run along an axis: zero direction components exercise the slab test.
    if (i % 7 == 0) ray.direction = glm::vec3(0.0f, 0.0f, i % 2 ? 1.0f : -1.0f);
    soup.rays.push_back(ray);
  }
  return soup;
}

class BvhAgainstBruteForce : public ::testing::TestWithParam<uint32_t> {};

TEST_P(BvhAgainstBruteForce, ClosestHitAndAnyHitAreIdentical) {
  const Soup soup = random_soup(GetParam(), 300 + 200 * int(GetParam()), 3000);
  const Bvh bvh(soup.triangles);
  int hits = 0;
  for (const Ray& ray : soup.rays) {
    const Hit expected = brute_force_closest(soup.triangles, ray);
    const Hit actual = bvh.closest_hit(ray);
    ASSERT_EQ(actual.triangle, expected.triangle);
    if (expected) {
      ++hits;
      EXPECT_EQ(actual.t, expected.t);
      EXPECT_EQ(actual.barycentric, expected.barycentric);
    }
    EXPECT_EQ(bvh.any_hit(ray), bool(expected));
  }
  // The soup is dense enough that both outcomes are tested.
  EXPECT_GT(hits, 300);
  EXPECT_LT(hits, 2700);
}

INSTANTIATE_TEST_SUITE_P(Soups, BvhAgainstBruteForce, ::testing::Values(1u, 2u, 3u, 4u));

TEST(Bvh, EmptyAndSingleTriangle) {
  const Bvh empty(std::vector<Triangle>{});
  Ray down{glm::vec3(0.2f, 1.0f, 0.2f), glm::vec3(0.0f, -1.0f, 0.0f)};
  EXPECT_FALSE(empty.closest_hit(down));
  EXPECT_FALSE(empty.any_hit(down));

  const std::vector<Triangle> one{{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 0, 1)}};
  const Bvh single(one);
  const Hit hit = single.closest_hit(down);
  ASSERT_TRUE(hit);
  EXPECT_FLOAT_EQ(hit.t, 1.0f);
  down.t_max = 0.5f;
  EXPECT_FALSE(single.any_hit(down));
}

// A ray through the shared edge of two triangles hits one of them (watertightness).
TEST(RayTriangle, SharedEdgeDoesNotLeak) {
  const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(1, 0, 1), d(0, 0, 1);
  const std::vector<Triangle> quad{{a, b, c}, {a, c, d}};
  const Bvh bvh(quad);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> along(0.0f, 1.0f);
  for (int i = 0; i < 1000; ++i) {
    const float s = along(random);
    const glm::vec3 on_diagonal(s, 0.0f, s);
    Ray ray{glm::vec3(0.3f, 2.0f, 0.7f), on_diagonal - glm::vec3(0.3f, 2.0f, 0.7f)};
    ray.t_max = 2.0f;
    EXPECT_TRUE(bvh.any_hit(ray)) << "s = " << s;
  }
}

}  // namespace
}  // namespace hatchlight::reference
