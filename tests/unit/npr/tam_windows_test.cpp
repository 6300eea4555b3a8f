// Issue 14: a cube's face fitted to 1 m shows a quarter to a half of a tonal art map tile, at
// mip levels 0 and 1 (its LOD 0.5 ... 1), so its mean ink is that part's. Every window of the
// default map a quarter and a half of the tile across (sliding by 1/32 of the tile, wrapping)
// must hold each tone's target ink. Plain best-candidate placement, whose stroke gaps fall
// where they happen to, strayed 0.038 / 0.085 (quarter tile, levels 0 / 1) and 0.015 / 0.037
// (half). The figures are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "npr/tonal_art_map.h"

namespace hatchlight::npr {
namespace {

// Bound per level and window side (quarter, half): the worst |window mean - target| over
// every tone. Measured 0.024 / 0.033 and 0.009 / 0.018.
constexpr double kMaxQuarterTileDeviation[2] = {0.03, 0.045};
constexpr double kMaxHalfTileDeviation[2] = {0.0125, 0.025};
constexpr int kWindowStrideDivisor = 32;

// Worst |mean - target| over the square windows of side size / divisor of one tone image.
double worst_window_deviation(const TonalArtMap& map, int level, int tone, int divisor) {
  const int size = map.levels[std::size_t(level)].size_texels;
  const auto image = map.tone_image(level, tone);
  // Summed-area table over the image tiled 2 x 2, so a window that wraps is one rectangle.
  const int span = 2 * size + 1;
  std::vector<double> sums(std::size_t(span) * std::size_t(span), 0.0);
  for (int y = 0; y < 2 * size; ++y)
    for (int x = 0; x < 2 * size; ++x)
      sums[std::size_t(y + 1) * span + std::size_t(x + 1)] =
          double(image[std::size_t(y % size) * size + std::size_t(x % size)]) / 255.0 +
          sums[std::size_t(y) * span + std::size_t(x + 1)] +
          sums[std::size_t(y + 1) * span + std::size_t(x)] -
          sums[std::size_t(y) * span + std::size_t(x)];
  const int side = size / divisor;
  const int stride = std::max(1, size / kWindowStrideDivisor);
  const double target = map.tone_target_ink[std::size_t(tone)];
  double worst = 0.0;
  for (int y = 0; y < size; y += stride)
    for (int x = 0; x < size; x += stride) {
      auto at = [&](int sx, int sy) { return sums[std::size_t(sy) * span + std::size_t(sx)]; };
      const double ink = at(x + side, y + side) - at(x, y + side) - at(x + side, y) + at(x, y);
      worst = std::max(worst, std::abs(ink / double(side * side) - target));
    }
  return worst;
}

double worst_over_tones(const TonalArtMap& map, int level, int divisor, bool print) {
  double worst = 0.0;
  for (int tone = 0; tone < map.tone_count(); ++tone) {
    const double deviation = worst_window_deviation(map, level, tone, divisor);
    if (print)
      std::printf("level %d (%4d texels), 1/%d-tile windows, tone %d (ink %.2f): worst %.4f\n",
                  level, map.levels[std::size_t(level)].size_texels, divisor, tone,
                  map.tone_target_ink[std::size_t(tone)], deviation);
    worst = std::max(worst, deviation);
  }
  return worst;
}

TEST(TamWindows, QuarterAndHalfTileWindowsHoldTheToneAtLevelsZeroAndOne) {
  const TonalArtMap map = generate_tonal_art_map(TonalArtMapParams{});
  for (int level = 0; level < 2; ++level) {
    EXPECT_LE(worst_over_tones(map, level, 4, true), kMaxQuarterTileDeviation[level])
        << "level " << level;
    EXPECT_LE(worst_over_tones(map, level, 2, true), kMaxHalfTileDeviation[level])
        << "level " << level;
  }
}

// The measure can tell: the same map with plain best-candidate placement strays further.
TEST(TamWindows, PlainBestCandidatePlacementStraysFurther) {
  TonalArtMapParams params;
  params.window_balance_weight = 0.0f;
  const TonalArtMap map = generate_tonal_art_map(params);
  const double level0 = worst_over_tones(map, 0, 4, false);
  const double level1 = worst_over_tones(map, 1, 4, false);
  std::printf("plain best candidate, 1/4-tile windows: level 0 %.4f, level 1 %.4f\n", level0,
              level1);
  EXPECT_GT(level0, kMaxQuarterTileDeviation[0]);
  EXPECT_GT(level1, kMaxQuarterTileDeviation[1]);
}

}  // namespace
}  // namespace hatchlight::npr
