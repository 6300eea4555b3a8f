#pragma once
// Hatch strokes for the tonal art map: their shape, how they are drawn into a
// toroidal coverage image, and where the next one goes (best candidate).
// Pure CPU; no GL.
#include <cstdint>
#include <random>
#include <vector>

#include "npr/ink_windows.h"

namespace hatchlight::npr {

// Coverage at or above this counts as "inked" (gap search, nesting tests).
inline constexpr float kInkedCoverage = 0.5f;

// One straight pen stroke, roughly along +u. Positions and length are in
// texture units so the same stroke can be drawn at every mip level; its width
// is not stored because it is constant in texels at every level.
struct HatchStroke {
  float center_u = 0.0f;         // [0,1), wraps
  float center_v = 0.0f;         // [0,1), wraps
  float length_fraction = 0.0f;  // of the texture width
  float angle_radians = 0.0f;    // from +u towards +v
  int tone = 0;                  // tone it was added to; also present in every darker tone (< tone)
  int level = 0;  // mip level it was added at; also present at every finer level (< level)
};

// How strokes vary so the hatching looks hand-drawn. Long, as a pen line or an
// engraver's burin cut is (Praun et al. 2001 place strokes that span most of
// the tile): 0.68 ... 0.92 of the tile, so at every mip level a stroke is most
// of that level's width; their ends, positions and slight angles differ, and
// tam_ink.glsl lays each tile down at an offset of its own, so no repeat shows.
struct StrokeStyle {
  float width_texels = 2.0f;             // same at every level
  float length_fraction = 0.8f;          // mean length, of the texture width
  float length_jitter_fraction = 0.15f;  // length uniform in mean * (1 ± this)
  float angle_jitter_radians = 0.03f;    // angle uniform in ± this
};

// Square ink-coverage image of one (tone, level) while it is being built:
// 0 = paper, 1 = full ink, row-major ink[y * size + x], x along u, y along v.
struct CoverageImage {
  explicit CoverageImage(int size) : size_texels(size), ink(std::size_t(size) * size, 0.0f) {}
  float at(int x, int y) const { return ink[std::size_t(y) * size_texels + x]; }
  double mean() const;

  int size_texels;
  std::vector<float> ink;
};

// Stroke with uniformly random centre and the style's length/angle jitter
// (tone and level left 0). Uses its own float mapping of the engine's output
// so the result does not depend on the standard library's distributions.
HatchStroke random_stroke(std::mt19937& rng, const StrokeStyle& style);

// Ink the stroke would add to the image (sum over texels, in texels), without
// drawing it.
double stroke_ink_gain(const CoverageImage& image, const HatchStroke& stroke, float width_texels);

// Draws the stroke (anti-aliased capsule, constant width in texels, wrapping
// at both edges; max with existing ink) and returns the ink it added. A stroke
// up to the tile's width long wraps onto its own start, never past it.
// With `windows`, the ink it adds is added to their blocks too.
double draw_stroke(CoverageImage& image, const HatchStroke& stroke, float width_texels,
                   InkWindows* windows = nullptr);

// Mitchell-style best candidate: of candidate_count random strokes, the one
// whose centre line lies farthest from existing ink in the v direction
// (toroidal), scored by the mean squared gap at points along its length.
// Scoring the whole length (not just its nearest point) makes it fill the
// largest gap rather than squeeze past one nearby stroke.
HatchStroke best_candidate_stroke(const CoverageImage& image, std::mt19937& rng,
                                  const StrokeStyle& style, int candidate_count);

// Best candidate that also keeps the mean ink of the tile's windows (ink_windows.h): each
// random candidate is first moved along u, by whole blocks of the windows, to where the
// windows' weight along its centre line is largest (its ink where they fall short, its gap
// where they have ink to spare; strokes span most of the tile, so where the gap lies decides
// a window's share), then scored by its gap as above, relative to the best candidate's, plus
// balance_weight times that mean weight in units of the ink one stroke adds to a quarter-tile
// window (which also sends it to the rows that fall short).
HatchStroke balanced_candidate_stroke(const CoverageImage& image, const InkWindows& windows,
                                      std::mt19937& rng, const StrokeStyle& style,
                                      int candidate_count, float width_texels,
                                      float balance_weight);

}  // namespace hatchlight::npr
