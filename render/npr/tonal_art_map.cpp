#include "npr/tonal_art_map.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <stdexcept>

namespace hatchlight::npr {
namespace {

// Blocks across a level's image for its windows' mean ink (ink_windows.h): windows slide by
// 1/32 of the tile (fewer blocks at levels under 32 texels).
constexpr int kInkWindowBlocks = 32;

void validate(const TonalArtMapParams& params) {
  auto fail = [](const char* what) {
    throw std::invalid_argument(std::string("tonal art map: ") + what);
  };
  if (params.tone_count < 2) fail("tone_count must be at least 2");
  if (params.size_texels < 1 || !std::has_single_bit(unsigned(params.size_texels)))
    fail("size_texels must be a power of two");
  if (params.min_stroke_level_size_texels < 1 ||
      !std::has_single_bit(unsigned(params.min_stroke_level_size_texels)) ||
      params.min_stroke_level_size_texels > params.size_texels)
    fail("min_stroke_level_size_texels must be a power of two no larger than size_texels");
  if (!(params.darkest_ink_coverage > 0.0f && params.darkest_ink_coverage <= 0.98f))
    fail("darkest_ink_coverage must lie in (0, 0.98]");
  const StrokeStyle& stroke = params.stroke;
  if (!(stroke.width_texels > 0.0f) || !(stroke.length_fraction > 0.0f) ||
      !(stroke.length_jitter_fraction >= 0.0f && stroke.length_jitter_fraction < 1.0f) ||
      params.candidates_per_stroke < 1)
    fail("stroke width, length and candidate count must be positive, length jitter in [0,1)");
  if (!(params.window_balance_weight >= 0.0f && std::isfinite(params.window_balance_weight)))
    fail("window_balance_weight must be finite and not negative");
  // A stroke must not reach round the tile past its own start (see for_each_stroke_texel),
  // and two rows of strokes with their anti-aliased edges and a texel of paper each must fit
  // across the coarsest stroke level, or its tones could not be told apart.
  const float coarsest = float(params.min_stroke_level_size_texels);
  const float longest = stroke.length_fraction * (1.0f + stroke.length_jitter_fraction);
  if (longest > 1.0f) fail("strokes must be no longer than the tile (length x (1 + jitter) <= 1)");
  if (2.0f * (stroke.width_texels + 3.0f) > coarsest)
    fail("strokes are too wide for min_stroke_level_size_texels; raise it or thin the strokes");
}

// Adds best-candidate strokes at `level` (and draws them at every finer
// level) until that level's mean ink is as close to target as one more stroke
// could get it: stop when the next stroke would overshoot by more than the
// shortfall it removes. Each goes where the level's quarter- and half-tile
// windows fall short of the target (balanced_candidate_stroke), unless
// window_balance_weight is 0.
void fill_level_to_target(std::vector<CoverageImage>& images, std::vector<double>& ink_sums,
                          int tone, int level, float target, const TonalArtMapParams& params,
                          std::mt19937& rng, std::vector<HatchStroke>& strokes) {
  const CoverageImage& image = images[level];
  const double target_sum = double(target) * double(image.ink.size());
  const float width = params.stroke.width_texels;
  // Guard for a target the strokes cannot reach; far above what any valid
  // parameter set needs.
  const std::size_t max_strokes = image.ink.size();
  const float balance = params.window_balance_weight;
  InkWindows windows(image.size_texels, std::min(kInkWindowBlocks, image.size_texels));
  for (std::size_t i = 0; i < image.ink.size(); ++i) windows.add(i, image.ink[i]);
  windows.update(target);
  for (std::size_t added = 0; ink_sums[level] < target_sum && added < max_strokes; ++added) {
    HatchStroke stroke =
        balance > 0.0f
            ? balanced_candidate_stroke(image, windows, rng, params.stroke,
                                        params.candidates_per_stroke, width, balance)
            : best_candidate_stroke(image, rng, params.stroke, params.candidates_per_stroke);
    stroke.tone = tone;
    stroke.level = level;
    const double shortfall = target_sum - ink_sums[level];
    if (stroke_ink_gain(image, stroke, width) - shortfall > shortfall) break;
    for (int finer = level; finer >= 0; --finer)
      ink_sums[finer] +=
          draw_stroke(images[finer], stroke, width, finer == level ? &windows : nullptr);
    windows.update(target);
    strokes.push_back(stroke);
  }
}

CoverageImage box_downsample(const CoverageImage& fine) {
  const int size = fine.size_texels / 2;
  CoverageImage coarse(size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x)
      coarse.ink[std::size_t(y) * size + x] =
          0.25f * (fine.at(2 * x, 2 * y) + fine.at(2 * x + 1, 2 * y) + fine.at(2 * x, 2 * y + 1) +
                   fine.at(2 * x + 1, 2 * y + 1));
  return coarse;
}

float mean_run_spacing_texels(const CoverageImage& image) {
  const int size = image.size_texels;
  std::size_t run_starts = 0;
  for (int x = 0; x < size; ++x)
    for (int y = 0; y < size; ++y)
      if (image.at(x, y) >= kInkedCoverage && image.at(x, (y + size - 1) % size) < kInkedCoverage)
        ++run_starts;
  const double texels = double(size) * double(size);
  return run_starts == 0 ? float(size) : float(texels / double(run_starts));
}

void store_quantized(const CoverageImage& image, int tone, TamMipLevel& level) {
  const std::size_t texels = image.ink.size();
  std::transform(
      image.ink.begin(), image.ink.end(), level.coverage.begin() + std::ptrdiff_t(tone * texels),
      [](float ink) { return std::uint8_t(std::lround(std::clamp(ink, 0.0f, 1.0f) * 255.0f)); });
}

}  // namespace

float tiles_per_hatch_unit(const TonalArtMapParams& params) {
  return float(kTamTexelsPerHatchUnit) / float(params.size_texels);
}

std::vector<float> tone_target_ink(const TonalArtMapParams& params) {
  std::vector<float> targets(std::size_t(params.tone_count));
  for (int tone = 0; tone < params.tone_count; ++tone)
    targets[tone] = params.darkest_ink_coverage * (1.0f - float(tone) / float(params.tone_count));
  return targets;
}

TonalArtMap generate_tonal_art_map(const TonalArtMapParams& params) {
  validate(params);
  TonalArtMap map;
  map.params = params;
  map.tone_target_ink = tone_target_ink(params);

  const int level_count = std::countr_zero(unsigned(params.size_texels)) + 1;
  const int stroke_level_count =
      level_count - std::countr_zero(unsigned(params.min_stroke_level_size_texels));
  for (int level = 0; level < level_count; ++level) {
    const int size = params.size_texels >> level;
    map.levels.push_back(
        {size, std::vector<std::uint8_t>(std::size_t(params.tone_count) * size * size)});
  }

  // Working images carry from the lightest tone to the darkest, which is what
  // nests every tone's strokes inside all darker tones.
  std::vector<CoverageImage> images;
  for (int level = 0; level < stroke_level_count; ++level)
    images.emplace_back(params.size_texels >> level);
  std::vector<double> ink_sums(std::size_t(stroke_level_count), 0.0);
  map.mean_stroke_spacing_texels.resize(std::size_t(params.tone_count));
  std::mt19937 rng(params.seed);

  for (int tone = params.tone_count - 1; tone >= 0; --tone) {
    for (int level = stroke_level_count - 1; level >= 0; --level)
      fill_level_to_target(images, ink_sums, tone, level, map.tone_target_ink[tone], params, rng,
                           map.strokes);
    for (int level = 0; level < stroke_level_count; ++level)
      store_quantized(images[level], tone, map.levels[level]);
    CoverageImage coarser = images.back();
    for (int level = stroke_level_count; level < level_count; ++level) {
      coarser = box_downsample(coarser);
      store_quantized(coarser, tone, map.levels[level]);
    }
    map.mean_stroke_spacing_texels[tone] = mean_run_spacing_texels(images.front());
  }
  return map;
}

std::span<const std::uint8_t> TonalArtMap::tone_image(int level, int tone) const {
  const TamMipLevel& mip = levels.at(std::size_t(level));
  const std::size_t texels = std::size_t(mip.size_texels) * mip.size_texels;
  return std::span<const std::uint8_t>(mip.coverage).subspan(std::size_t(tone) * texels, texels);
}

ToneBlendWeights tone_blend_weights(float t, int tone_count) {
  // Knot j < tone_count is tone image j at t = j / tone_count; knot
  // tone_count is paper at t = 1. Mirrors the GLSL in the header.
  if (tone_count < 1)
    throw std::invalid_argument("tone_blend_weights: tone_count must be at least 1");
  ToneBlendWeights weights;
  weights.tone.assign(std::size_t(tone_count), 0.0f);
  const float s = std::clamp(t, 0.0f, 1.0f) * float(tone_count);
  const int lower = std::min(int(std::floor(s)), tone_count - 1);
  const float upper_weight = s - float(lower);
  weights.tone[lower] = 1.0f - upper_weight;
  if (lower + 1 == tone_count)
    weights.paper = upper_weight;
  else
    weights.tone[lower + 1] = upper_weight;
  return weights;
}

float expected_ink(float t, std::span<const float> tone_target_ink) {
  const ToneBlendWeights weights = tone_blend_weights(t, int(tone_target_ink.size()));
  float ink = 0.0f;
  for (std::size_t tone = 0; tone < tone_target_ink.size(); ++tone)
    ink += weights.tone[tone] * tone_target_ink[tone];
  return ink;
}

}  // namespace hatchlight::npr
