// Issue 14: the tonal art map's strokes are pen lines, not dashes. At every stroke level of
// 64 texels or more (what a tile of about 45 px or more on screen shows, the G-buffer picking
// a texel about a pixel), the median stroke of a mid tone is at least 6 times the tone's line
// spacing (centre to centre across the hatch) long, in that level's texels. Below, it cannot
// be: the strokes keep their width in texels, so the spacing does too (about 5 texels in the
// mid tones), and a stroke is at most a tile long (at 32 texels the ratio is 4 to 5).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "npr/tonal_art_map.h"

namespace hatchlight::npr {
namespace {

constexpr double kMinLengthOverSpacing = 6.0;
constexpr int kSmallestMeasuredLevelTexels = 64;
constexpr std::uint8_t kInkedLevelByte = 128;

const TonalArtMap& default_stroke_map() {
  static const TonalArtMap map = generate_tonal_art_map(TonalArtMapParams{});
  return map;
}

// Texels per run start along v (the mean centre-to-centre distance of strokes across the
// hatch) of one tone image of one level.
double line_spacing_texels(const TonalArtMap& map, int level, int tone) {
  const int size = map.levels[std::size_t(level)].size_texels;
  const auto image = map.tone_image(level, tone);
  std::size_t starts = 0;
  for (int x = 0; x < size; ++x)
    for (int y = 0; y < size; ++y)
      starts += image[std::size_t(y) * size + x] >= kInkedLevelByte &&
                image[std::size_t((y + size - 1) % size) * size + x] < kInkedLevelByte;
  return starts == 0 ? double(size) : double(size) * double(size) / double(starts);
}

// Median length, in the level's texels, of the strokes a tone image shows at a level: those
// added at that tone or a lighter one, at that level or a coarser one.
double median_stroke_texels(const TonalArtMap& map, int level, int tone) {
  std::vector<float> lengths;
  for (const HatchStroke& stroke : map.strokes)
    if (stroke.tone >= tone && stroke.level >= level)
      lengths.push_back(stroke.length_fraction * float(map.levels[std::size_t(level)].size_texels));
  if (lengths.empty()) return 0.0;
  std::nth_element(lengths.begin(), lengths.begin() + std::ptrdiff_t(lengths.size() / 2),
                   lengths.end());
  return lengths[lengths.size() / 2];
}

// The worst (smallest) median stroke length over line spacing of the mid tones (target ink
// 0.25 ... 0.5: past half ink the runs merge) at the levels of 64 texels and more.
double worst_mid_tone_ratio(const TonalArtMap& map, bool print) {
  double worst = 1e9;
  for (int level = 0; level < map.level_count(); ++level) {
    const int size = map.levels[std::size_t(level)].size_texels;
    if (size < kSmallestMeasuredLevelTexels || size < map.params.min_stroke_level_size_texels)
      continue;
    for (int tone = 0; tone < map.tone_count(); ++tone) {
      const float target = map.tone_target_ink[std::size_t(tone)];
      if (target < 0.25f || target > 0.5f) continue;
      const double length = median_stroke_texels(map, level, tone);
      const double spacing = line_spacing_texels(map, level, tone);
      if (print)
        std::printf(
            "level %3d texels, tone %d (ink %.2f): median stroke %.1f, spacing %.2f, "
            "ratio %.1f\n",
            size, tone, target, length, spacing, length / spacing);
      worst = std::min(worst, length / spacing);
    }
  }
  return worst;
}

TEST(StrokeLength, MidToneStrokesAreManyLineSpacingsLongAtEveryMeasuredLevel) {
  EXPECT_GE(worst_mid_tone_ratio(default_stroke_map(), true), kMinLengthOverSpacing);
}

// The measure can tell: strokes of a third of the tile (dashes) fall short of it.
TEST(StrokeLength, DashesFallShort) {
  TonalArtMapParams params;
  params.size_texels = 64;
  params.stroke.length_fraction = 0.3f;
  EXPECT_LT(worst_mid_tone_ratio(generate_tonal_art_map(params), false), kMinLengthOverSpacing);
}

// Lengths vary (Praun et al.: vary length, position and slight angle).
TEST(StrokeLength, LengthsAndAnglesVary) {
  const TonalArtMap& map = default_stroke_map();
  const auto [shortest, longest] = std::minmax_element(
      map.strokes.begin(), map.strokes.end(), [](const HatchStroke& a, const HatchStroke& b) {
        return a.length_fraction < b.length_fraction;
      });
  EXPECT_GT(longest->length_fraction - shortest->length_fraction, 0.15f);
  EXPECT_GE(shortest->length_fraction, 0.6f);
  EXPECT_LE(longest->length_fraction, 1.0f);
  const auto [least, most] = std::minmax_element(
      map.strokes.begin(), map.strokes.end(),
      [](const HatchStroke& a, const HatchStroke& b) { return a.angle_radians < b.angle_radians; });
  EXPECT_GT(most->angle_radians - least->angle_radians, 0.02f);
}

}  // namespace
}  // namespace hatchlight::npr
