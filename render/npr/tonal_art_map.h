#pragma once
// Tonal art map (Praun et al. 2001), generated on the CPU at start-up.
//
// Tones: index 0 = darkest hatching ... tone_count-1 = lightest; "bare paper"
// is not an image, it is the tone value t = 1. Tone i sits at tone value
// t_i = i / tone_count and its target mean ink coverage is
//     target_i = darkest_ink_coverage * (1 - t_i)
// i.e. ink evenly spaced from the lightest tone down to the darkest, and the
// blend below makes the expected ink exactly darkest_ink_coverage * (1 - t).
//
// Mip chain: level 0 = size_texels (finest) ... the last level is 1x1; every
// level is stored so the renderer uploads each one itself (never
// glGenerateMipmap). Levels from size_texels down to
// min_stroke_level_size_texels hold strokes drawn at constant width in texels;
// smaller levels are 2x2 box means of the level above (there one stroke would
// span the texture and overshoot the tone target).
//
// Nesting: every stroke of a tone is in all darker tones at the same level,
// and a stroke added at a coarse level is in all finer levels of that tone,
// so per texel the ink never decreases towards darker tones.
//
// Blend weights (GLSL-ready, N = tone_count; knot j < N is tone image j,
// knot N is paper):
//     float s = clamp(t, 0.0, 1.0) * float(N);
//     int   k = min(int(floor(s)), N - 1);
//     float f = s - float(k);
//     weight[k] = 1.0 - f;  weight[k + 1] = f;   // all other weights 0
//     ink = weight[k] * image_k + weight[k + 1] * (k + 1 == N ? 0.0 : image_k+1);
#include <cstdint>
#include <span>
#include <vector>

#include "npr/stroke_placement.h"

namespace hatchlight::npr {

// Texels of the finest level per unit of the meshes' hatch coordinates (times the style's
// hatch_density): what fixes the strokes' width and spacing on a surface. A tile spans
// size_texels / kTamTexelsPerHatchUnit units; 1024 texels (four units) give strokes, a
// fraction of the tile long, four times the length on a surface that a 256-texel tile gave,
// at the same line spacing (issue 14: strokes that read as pen lines, not dashes; tam_ink.glsl
// cuts them at the tiles' seams, so a tile must be several times a stroke's wanted length).
// The cost is memory and start-up: 1024^2 x 2 layers x RGBA8 = 8 MiB (+1/3 for the mips) a
// style, and the map takes about 0.35 s to make on one core of the 2-core CI machine (0.27 s
// before its strokes were placed for the windows, ink_windows.h).
inline constexpr int kTamTexelsPerHatchUnit = 256;

struct TonalArtMapParams {
  int tone_count = 6;                     // >= 2; 6+ for a smooth ramp
  int size_texels = 1024;                 // finest level, power of two
  int min_stroke_level_size_texels = 16;  // coarsest level with strokes, power of two
  float darkest_ink_coverage = 0.92f;     // target of tone 0; t = 0 reads near black
  StrokeStyle stroke;                     // width, length and jitter
  int candidates_per_stroke = 32;         // best-candidate K
  // How much a candidate's share of the windows' shortfall counts against its gap
  // (balanced_candidate_stroke); 0: plain best candidate, whose quarter-tile windows' mean
  // ink strays up to 0.04 (finest level) and 0.085 (the next) from the tone.
  float window_balance_weight = 0.6f;
  std::uint32_t seed = 0x4A7C11u;  // std::mt19937 seed
};

// One mip level: tone_count images of size_texels^2 texels back to back
// (tone 0 first), each row-major [y * size + x], x along u, y along v;
// 0 = paper, 255 = full ink. The layout matches one glTexImage3D call per
// level of a GL_TEXTURE_2D_ARRAY with depth tone_count.
struct TamMipLevel {
  int size_texels = 0;
  std::vector<std::uint8_t> coverage;
};

struct TonalArtMap {
  TonalArtMapParams params;
  std::vector<float> tone_target_ink;  // per tone, index 0 darkest
  std::vector<TamMipLevel> levels;     // [0] finest ... last 1x1
  std::vector<HatchStroke> strokes;    // every stroke, in the order added
  // Per tone at the finest level: size^2 / (number of ink runs along v over
  // all columns) - the mean centre-to-centre distance of strokes across the
  // hatch direction, for choosing a blur sigma. It grows towards the lightest
  // tone; past about half ink the runs merge, so dark tones read large too and
  // the light tones' figures are the ones that mean stroke spacing.
  std::vector<float> mean_stroke_spacing_texels;

  int tone_count() const { return params.tone_count; }
  int level_count() const { return int(levels.size()); }
  std::span<const std::uint8_t> tone_image(int level, int tone) const;
};

// Tiles of the map per unit of hatch coordinates: kTamTexelsPerHatchUnit / size_texels.
float tiles_per_hatch_unit(const TonalArtMapParams& params);

// Target mean ink coverage per tone (index 0 darkest), as documented above.
std::vector<float> tone_target_ink(const TonalArtMapParams& params);

// Throws std::invalid_argument for sizes that are not powers of two,
// min_stroke_level_size_texels > size_texels, tone_count < 2,
// darkest_ink_coverage outside (0, 0.98], a non-positive stroke width /
// length / candidate count, strokes longer than the tile (longest length
// fraction > 1) or too wide for the coarsest stroke level
// (2 * (width + 3) > size).
TonalArtMap generate_tonal_art_map(const TonalArtMapParams& params);

struct ToneBlendWeights {
  float paper = 0.0f;
  std::vector<float> tone;  // index 0 darkest
};

// Weights of paper and the tone images for tone value t (clamped to [0,1]);
// they sum to 1, at most two adjacent knots are non-zero, linear in between.
// Throws std::invalid_argument when tone_count < 1.
ToneBlendWeights tone_blend_weights(float t, int tone_count);

// Sum of weight * target (paper's target is 0): the mean ink the blend shows.
float expected_ink(float t, std::span<const float> tone_target_ink);

}  // namespace hatchlight::npr
