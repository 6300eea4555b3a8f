#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "npr/stroke_placement.h"
#include "npr/tonal_art_map.h"

namespace hatchlight::npr {
namespace {

// 0.5 coverage in the stored bytes.
constexpr std::uint8_t kInkedByte = 128;

// The default map's parameters at 256 texels instead of 1024: what these tests hold (nesting,
// mip levels, seams, placement) does not depend on the size, and each test runs in a process
// of its own (a 1024-texel map takes about 0.3 s to make). stroke_length_test.cpp measures
// the default size.
const TonalArtMap& default_map() {
  static const TonalArtMap map = [] {
    TonalArtMapParams params;
    params.size_texels = 256;
    return generate_tonal_art_map(params);
  }();
  return map;
}

double mean_ink(std::span<const std::uint8_t> image) {
  return std::accumulate(image.begin(), image.end(), 0.0) / (255.0 * double(image.size()));
}

int stroke_level_count(const TonalArtMap& map) {
  int count = 0;
  while (count < map.level_count() &&
         map.levels[count].size_texels >= map.params.min_stroke_level_size_texels)
    ++count;
  return count;
}

// Byte of a tone image at a point given in texture units (wrapped).
std::uint8_t sample(const TonalArtMap& map, int level, int tone, float u, float v) {
  const int size = map.levels[level].size_texels;
  auto wrap = [size](float coordinate) {
    const int index = int(std::floor(coordinate * float(size)));
    return ((index % size) + size) % size;
  };
  return map.tone_image(level, tone)[std::size_t(wrap(v)) * size + wrap(u)];
}

// Variance of mean ink over block×block tiles of an image.
double block_variance(const std::vector<float>& ink, int size, int block) {
  std::vector<double> means;
  for (int by = 0; by < size; by += block)
    for (int bx = 0; bx < size; bx += block) {
      double sum = 0.0;
      for (int y = by; y < by + block; ++y)
        for (int x = bx; x < bx + block; ++x) sum += ink[std::size_t(y) * size + x];
      means.push_back(sum / double(block * block));
    }
  const double mean = std::accumulate(means.begin(), means.end(), 0.0) / double(means.size());
  double variance = 0.0;
  for (double m : means) variance += (m - mean) * (m - mean);
  return variance / double(means.size());
}

TEST(TonalArtMap, MipChainRunsFromSizeDownToOneTexel) {
  const TonalArtMap& map = default_map();
  ASSERT_EQ(map.level_count(), 9);
  for (int level = 0; level < map.level_count(); ++level) {
    EXPECT_EQ(map.levels[level].size_texels, 256 >> level);
    EXPECT_EQ(map.levels[level].coverage.size(),
              std::size_t(map.tone_count()) * (256 >> level) * (256 >> level));
  }
}

TEST(TonalArtMap, TargetsAreEvenlySpacedFromLightestToDarkest) {
  const TonalArtMap& map = default_map();
  ASSERT_EQ(map.tone_target_ink.size(), 6u);
  EXPECT_FLOAT_EQ(map.tone_target_ink[0], 0.92f);
  for (int tone = 1; tone < 6; ++tone)
    EXPECT_NEAR(map.tone_target_ink[tone - 1] - map.tone_target_ink[tone], 0.92f / 6.0f, 1e-6f);
}

TEST(TonalArtMap, FinestLevelMeanInkWithinTwoHundredthsOfTarget) {
  const TonalArtMap& map = default_map();
  for (int tone = 0; tone < map.tone_count(); ++tone)
    EXPECT_NEAR(mean_ink(map.tone_image(0, tone)), map.tone_target_ink[tone], 0.02)
        << "tone " << tone;
}

// The fill stops within half a stroke of the target, so a level's error is
// bounded by half the ink of the longest possible stroke there (plus byte
// rounding); box levels inherit the coarsest stroke level's mean.
TEST(TonalArtMap, CoarserLevelsMeanInkWithinHalfAStrokeOfTarget) {
  const TonalArtMap& map = default_map();
  const StrokeStyle& style = map.params.stroke;
  const float longest = style.length_fraction * (1.0f + style.length_jitter_fraction);
  const int stroke_levels = stroke_level_count(map);
  for (int level = 1; level < map.level_count(); ++level) {
    const float size = float(map.levels[std::min(level, stroke_levels - 1)].size_texels);
    const double stroke_ink =
        (longest * size + style.width_texels + 1.0f) * (style.width_texels + 1.0f);
    const double tolerance = 0.5 * stroke_ink / double(size * size) + 0.01;
    for (int tone = 0; tone < map.tone_count(); ++tone)
      EXPECT_NEAR(mean_ink(map.tone_image(level, tone)), map.tone_target_ink[tone], tolerance)
          << "level " << level << " tone " << tone;
  }
}

TEST(TonalArtMap, DarkerTonesKeepEveryInkedTexelOfLighterTones) {
  const TonalArtMap& map = default_map();
  for (int level = 0; level < map.level_count(); ++level)
    for (int tone = 1; tone < map.tone_count(); ++tone) {
      const auto lighter = map.tone_image(level, tone);
      const auto darker = map.tone_image(level, tone - 1);
      std::size_t lost = 0;
      for (std::size_t i = 0; i < lighter.size(); ++i)
        lost += lighter[i] >= kInkedByte && darker[i] < kInkedByte;
      EXPECT_EQ(lost, 0u) << "level " << level << " tone " << tone;
    }
}

TEST(TonalArtMap, StrokesAppearAtFinerLevelsAndDarkerTonesButNotLighter) {
  const TonalArtMap& map = default_map();
  ASSERT_FALSE(map.strokes.empty());
  std::size_t missing = 0;
  for (const HatchStroke& stroke : map.strokes)
    for (int level = 0; level <= stroke.level; ++level)
      for (int tone = 0; tone <= stroke.tone; ++tone)
        missing += sample(map, level, tone, stroke.center_u, stroke.center_v) < kInkedByte;
  EXPECT_EQ(missing, 0u);
  // Strokes are recorded at every stroke level and tone, coarsest level first within a tone.
  for (int tone = 0; tone < map.tone_count(); ++tone)
    for (int level = 0; level < stroke_level_count(map); ++level)
      EXPECT_TRUE(
          std::any_of(map.strokes.begin(), map.strokes.end(),
                      [&](const HatchStroke& s) { return s.tone == tone && s.level == level; }))
          << "tone " << tone << " level " << level;
}

TEST(TonalArtMap, LevelsBelowTheStrokeLevelsAreBoxMeans) {
  const TonalArtMap& map = default_map();
  for (int level = stroke_level_count(map); level < map.level_count(); ++level) {
    const int size = map.levels[level].size_texels;
    for (int tone = 0; tone < map.tone_count(); ++tone) {
      const auto fine = map.tone_image(level - 1, tone);
      const auto coarse = map.tone_image(level, tone);
      for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
          auto at = [&](int fx, int fy) { return double(fine[std::size_t(fy) * 2 * size + fx]); };
          const double box = 0.25 * (at(2 * x, 2 * y) + at(2 * x + 1, 2 * y) +
                                     at(2 * x, 2 * y + 1) + at(2 * x + 1, 2 * y + 1));
          // Each level is rounded from floats, so allow a byte of drift per level.
          EXPECT_NEAR(coarse[std::size_t(y) * size + x], box,
                      1.0 * (level - stroke_level_count(map) + 1));
        }
    }
  }
}

TEST(TonalArtMap, StrokeCrossingTheSeamContinuesOnTheOtherSide) {
  const TonalArtMap& map = default_map();
  int crossing = 0;
  for (const HatchStroke& stroke : map.strokes) {
    const float half = 0.5f * stroke.length_fraction;
    const float du = std::cos(stroke.angle_radians), dv = std::sin(stroke.angle_radians);
    // Walk from the centre towards the seam it crosses and a few texels beyond.
    const float direction = stroke.center_u + half > 1.0f   ? 1.0f
                            : stroke.center_u - half < 0.0f ? -1.0f
                                                            : 0.0f;
    if (direction == 0.0f) continue;
    const float beyond = direction > 0 ? (1.0f - stroke.center_u) : stroke.center_u;
    const float along = std::min(half - 3.0f / 256.0f, beyond + 3.0f / 256.0f);
    if (along <= beyond) continue;  // the stroke ends too close to the seam to tell
    ++crossing;
    const float u = stroke.center_u + direction * along * du,
                v = stroke.center_v + direction * along * dv;
    EXPECT_GE(sample(map, 0, stroke.tone, u, v), kInkedByte) << "stroke at u=" << stroke.center_u;
  }
  EXPECT_GT(crossing, 10);
}

// A clipped stroke would end at one edge with nothing on the other side, so
// the seam would differ more than neighbouring interior columns do.
TEST(TonalArtMap, SeamColumnsAreNoLessContinuousThanInteriorColumns) {
  const TonalArtMap& map = default_map();
  const int size = map.levels[0].size_texels;
  for (int tone = 0; tone < map.tone_count(); ++tone) {
    const auto image = map.tone_image(0, tone);
    auto column_step = [&](int left, int right) {
      double sum = 0.0;
      for (int y = 0; y < size; ++y)
        sum += std::abs(int(image[std::size_t(y) * size + left]) -
                        int(image[std::size_t(y) * size + right]));
      return sum / size;
    };
    double interior = 0.0;
    for (int x = 0; x + 1 < size; ++x) interior += column_step(x, x + 1);
    interior /= size - 1;
    EXPECT_LE(column_step(size - 1, 0), 1.5 * interior + 1.0) << "tone " << tone;
  }
}

// Same stroke count and stroke style, centres uniformly random: tiles of
// random hatching vary more because strokes clump and leave holes. The random
// baseline is averaged over several draws so one lucky draw cannot decide.
TEST(TonalArtMap, BestCandidatePlacementIsMoreEvenThanRandomPlacement) {
  const TonalArtMap& map = default_map();
  const int size = map.levels[0].size_texels;
  constexpr int kBlockTexels = 16;
  constexpr int kRandomDraws = 8;
  std::mt19937 rng(12345u);
  for (int tone = 0; tone < map.tone_count(); ++tone) {
    const std::size_t count =
        std::size_t(std::count_if(map.strokes.begin(), map.strokes.end(),
                                  [&](const HatchStroke& s) { return s.tone >= tone; }));
    double random_variance = 0.0;
    for (int draw = 0; draw < kRandomDraws; ++draw) {
      CoverageImage random(size);
      for (std::size_t i = 0; i < count; ++i)
        draw_stroke(random, random_stroke(rng, map.params.stroke), map.params.stroke.width_texels);
      random_variance += block_variance(random.ink, size, kBlockTexels) / kRandomDraws;
    }
    const auto bytes = map.tone_image(0, tone);
    std::vector<float> placed(bytes.begin(), bytes.end());
    for (float& ink : placed) ink /= 255.0f;
    EXPECT_LT(block_variance(placed, size, kBlockTexels), 0.75 * random_variance)
        << "tone " << tone;
  }
}

TEST(TonalArtMap, MeanStrokeSpacingGrowsTowardsLighterTones) {
  const TonalArtMap& map = default_map();
  ASSERT_EQ(map.mean_stroke_spacing_texels.size(), std::size_t(map.tone_count()));
  const int lightest = map.tone_count() - 1;
  // Runs about a stroke width thick covering the target fraction of each column.
  const float width = map.params.stroke.width_texels;
  const float predicted = width / map.tone_target_ink[lightest];
  EXPECT_GT(map.mean_stroke_spacing_texels[lightest], 0.7f * predicted);
  EXPECT_LT(map.mean_stroke_spacing_texels[lightest], 1.5f * predicted);
  // Until about half ink, where runs start merging and the count of runs
  // stops meaning the count of strokes.
  for (int tone = 1; tone < map.tone_count(); ++tone)
    if (map.tone_target_ink[tone - 1] <= 0.5f) {
      EXPECT_GT(map.mean_stroke_spacing_texels[tone], map.mean_stroke_spacing_texels[tone - 1])
          << "tone " << tone;
    }
}

TEST(TonalArtMap, SameSeedGivesIdenticalBytesAndAnotherSeedDoesNot) {
  TonalArtMapParams params;
  params.size_texels = 64;
  const TonalArtMap first = generate_tonal_art_map(params);
  const TonalArtMap second = generate_tonal_art_map(params);
  params.seed += 1;
  const TonalArtMap reseeded = generate_tonal_art_map(params);
  bool any_difference = false;
  for (int level = 0; level < first.level_count(); ++level) {
    EXPECT_EQ(first.levels[level].coverage, second.levels[level].coverage) << "level " << level;
    any_difference |= first.levels[level].coverage != reseeded.levels[level].coverage;
  }
  EXPECT_TRUE(any_difference);
}

TEST(TonalArtMap, DefaultIsOneThousandTwentyFourTexelsFourHatchUnitsWide) {
  EXPECT_EQ(TonalArtMapParams{}.size_texels, 1024);
  EXPECT_FLOAT_EQ(tiles_per_hatch_unit(TonalArtMapParams{}), 0.25f);
}

TEST(TonalArtMap, RejectsInvalidParams) {
  auto with = [](auto change) {
    TonalArtMapParams params;
    change(params);
    return params;
  };
  EXPECT_THROW(generate_tonal_art_map(with([](auto& p) { p.size_texels = 200; })),
               std::invalid_argument);
  EXPECT_THROW(generate_tonal_art_map(with([](auto& p) { p.tone_count = 1; })),
               std::invalid_argument);
  EXPECT_THROW(generate_tonal_art_map(with([](auto& p) { p.min_stroke_level_size_texels = 2048; })),
               std::invalid_argument);
  EXPECT_THROW(generate_tonal_art_map(with([](auto& p) { p.min_stroke_level_size_texels = 8; })),
               std::invalid_argument);
  EXPECT_THROW(generate_tonal_art_map(with([](auto& p) { p.darkest_ink_coverage = 1.0f; })),
               std::invalid_argument);
  EXPECT_THROW(generate_tonal_art_map(with([](auto& p) { p.stroke.width_texels = 0.0f; })),
               std::invalid_argument);
  EXPECT_THROW(generate_tonal_art_map(with([](auto& p) { p.stroke.length_fraction = 0.9f; })),
               std::invalid_argument);
  EXPECT_THROW(tone_blend_weights(0.5f, 0), std::invalid_argument);
}

TEST(ToneBlend, WeightsSumToOneAndAreNonNegativeAcrossTheRange) {
  for (int tone_count : {2, 6, 8}) {
    std::vector<float> sweep{0.0f, 1.0f, -0.5f, 1.5f};
    for (int i = 0; i <= 10000; ++i) sweep.push_back(float(i) / 10000.0f);
    for (float t : sweep) {
      const ToneBlendWeights weights = tone_blend_weights(t, tone_count);
      ASSERT_EQ(weights.tone.size(), std::size_t(tone_count));
      float sum = weights.paper;
      EXPECT_GE(weights.paper, 0.0f);
      for (float w : weights.tone) {
        EXPECT_GE(w, 0.0f) << "t " << t;
        sum += w;
      }
      EXPECT_NEAR(sum, 1.0f, 1e-6f) << "t " << t << " tones " << tone_count;
    }
  }
}

TEST(ToneBlend, EndsAndKnotsSelectOneImage) {
  const ToneBlendWeights black = tone_blend_weights(0.0f, 6);
  EXPECT_EQ(black.tone[0], 1.0f);
  EXPECT_EQ(black.paper, 0.0f);
  const ToneBlendWeights paper = tone_blend_weights(1.0f, 6);
  EXPECT_EQ(paper.paper, 1.0f);
  EXPECT_EQ(tone_blend_weights(2.0f, 6).paper, 1.0f);
  EXPECT_EQ(tone_blend_weights(-1.0f, 6).tone[0], 1.0f);
  EXPECT_NEAR(tone_blend_weights(3.0f / 6.0f, 6).tone[3], 1.0f, 1e-6f);
  const ToneBlendWeights between = tone_blend_weights(3.5f / 6.0f, 6);
  EXPECT_NEAR(between.tone[3], 0.5f, 1e-5f);
  EXPECT_NEAR(between.tone[4], 0.5f, 1e-5f);
}

TEST(ToneBlend, ExpectedInkFallsMonotonicallyFromDarkestTargetToPaper) {
  const std::vector<float>& targets = default_map().tone_target_ink;
  EXPECT_FLOAT_EQ(expected_ink(0.0f, targets), targets[0]);
  EXPECT_EQ(expected_ink(1.0f, targets), 0.0f);
  float previous = expected_ink(0.0f, targets);
  for (int i = 1; i <= 10000; ++i) {
    const float ink = expected_ink(float(i) / 10000.0f, targets);
    EXPECT_LE(ink, previous + 1e-6f) << "t " << float(i) / 10000.0f;
    previous = ink;
  }
}

}  // namespace
}  // namespace hatchlight::npr
