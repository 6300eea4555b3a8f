#include "npr/stroke_placement.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hatchlight::npr {
namespace {

// [0,1) from the engine's 32 bits: portable, unlike uniform_real_distribution.
float unit_float(std::mt19937& rng) { return float(rng() >> 8) * (1.0f / 16777216.0f); }

int wrap_index(int index, int size) { return ((index % size) + size) % size; }

// The stroke as a segment in one image's texel space (texel centres at i + 0.5).
struct StrokeSegment {
  float center_x, center_y;
  float direction_x, direction_y;
  float half_length_texels;
};

StrokeSegment segment_in_texels(const HatchStroke& stroke, int size) {
  return {stroke.center_u * float(size), stroke.center_v * float(size),
          std::cos(stroke.angle_radians), std::sin(stroke.angle_radians),
          0.5f * stroke.length_fraction * float(size)};
}

// Calls visit(texel_index, stroke_coverage) once per texel the stroke touches.
// Coverage is a one-texel linear ramp across the capsule's edge (box-filtered
// anti-aliasing). The bounding box is walked unwrapped, at most one image
// across, and mapped modulo the size; each texel's offset from the centre is
// taken to the nearest of the centre's toroidal copies, so a stroke nearly as
// long as the tile (whose box would overlap itself) still visits each texel
// once, with the coverage of its nearer end.
template <typename Visit>
void for_each_stroke_texel(int size, const HatchStroke& stroke, float width_texels, Visit&& visit) {
  const StrokeSegment seg = segment_in_texels(stroke, size);
  const float radius = 0.5f * width_texels;
  const float reach_x = std::abs(seg.direction_x) * seg.half_length_texels + radius + 1.0f;
  const float reach_y = std::abs(seg.direction_y) * seg.half_length_texels + radius + 1.0f;
  const float size_texels = float(size);
  const int x_begin = int(std::floor(seg.center_x - reach_x));
  const int x_end = std::min(int(std::floor(seg.center_x + reach_x)), x_begin + size - 1);
  const int y_begin = int(std::floor(seg.center_y - reach_y));
  const int y_end = std::min(int(std::floor(seg.center_y + reach_y)), y_begin + size - 1);
  auto nearest_copy = [size_texels](float offset) {
    return offset - size_texels * std::round(offset / size_texels);
  };
  for (int y = y_begin; y <= y_end; ++y) {
    const float offset_y = nearest_copy(float(y) + 0.5f - seg.center_y);
    const std::size_t row = std::size_t(wrap_index(y, size)) * size;
    for (int x = x_begin; x <= x_end; ++x) {
      const float offset_x = nearest_copy(float(x) + 0.5f - seg.center_x);
      const float along = std::clamp(offset_x * seg.direction_x + offset_y * seg.direction_y,
                                     -seg.half_length_texels, seg.half_length_texels);
      const float across_x = offset_x - along * seg.direction_x;
      const float across_y = offset_y - along * seg.direction_y;
      const float distance = std::sqrt(across_x * across_x + across_y * across_y);
      const float coverage = std::clamp(radius + 0.5f - distance, 0.0f, 1.0f);
      if (coverage > 0.0f) visit(row + wrap_index(x, size), coverage);
    }
  }
}

// Distance in texels along v from y to the nearest inked texel centre of one
// column, toroidally; half the size when the column holds no ink.
float vertical_gap_texels(const CoverageImage& image, int column, float y) {
  const int size = image.size_texels;
  const int row = int(std::floor(y));
  for (int step = 0; step <= size / 2; ++step) {
    const bool above = image.at(column, wrap_index(row + step, size)) >= kInkedCoverage;
    const bool below = image.at(column, wrap_index(row - step, size)) >= kInkedCoverage;
    if (above || below) {
      const float above_distance = above ? std::abs(float(row + step) + 0.5f - y) : float(size);
      const float below_distance = below ? std::abs(y - float(row - step) - 0.5f) : float(size);
      return std::min(above_distance, below_distance);
    }
  }
  return 0.5f * float(size);
}

// Mean squared gap along the stroke's centre line, sampled at evenly spaced
// points, in texels²; squaring favours the candidate reaching into the
// largest gap.
float mean_squared_gap(const CoverageImage& image, const HatchStroke& stroke) {
  constexpr int kSamples = 8;
  const int size = image.size_texels;
  const StrokeSegment seg = segment_in_texels(stroke, size);
  float total = 0.0f;
  for (int i = 0; i < kSamples; ++i) {
    const float along = (2.0f * (float(i) + 0.5f) / kSamples - 1.0f) * seg.half_length_texels;
    const float x = seg.center_x + along * seg.direction_x;
    const float y = seg.center_y + along * seg.direction_y;
    const float wrapped_y = y - float(size) * std::floor(y / float(size));
    const float gap = vertical_gap_texels(image, wrap_index(int(std::floor(x)), size), wrapped_y);
    total += gap * gap;
  }
  return total / kSamples;
}

// Moves the stroke along u by the whole number of blocks that puts the largest mean window
// weight under its centre line (sampled at evenly spaced points) and returns that mean.
double shift_to_largest_weight(const InkWindows& windows, HatchStroke& stroke) {
  constexpr int kSamples = 16;
  const int blocks = windows.blocks_per_side();
  const StrokeSegment seg = segment_in_texels(stroke, blocks);  // in blocks
  int block_x[kSamples], block_y[kSamples];
  for (int i = 0; i < kSamples; ++i) {
    const float along = (2.0f * (float(i) + 0.5f) / kSamples - 1.0f) * seg.half_length_texels;
    block_x[i] = wrap_index(int(std::floor(seg.center_x + along * seg.direction_x)), blocks);
    block_y[i] = wrap_index(int(std::floor(seg.center_y + along * seg.direction_y)), blocks);
  }
  int best_shift = 0;
  double best_sum = -1e300;
  for (int shift = 0; shift < blocks; ++shift) {
    double sum = 0.0;
    for (int i = 0; i < kSamples; ++i)
      sum += windows.block_weight((block_x[i] + shift) & (blocks - 1), block_y[i]);
    if (sum > best_sum) {
      best_sum = sum;
      best_shift = shift;
    }
  }
  const float u = stroke.center_u + float(best_shift) / float(blocks);
  stroke.center_u = u - std::floor(u);
  return best_sum / kSamples;
}

}  // namespace

double CoverageImage::mean() const {
  return std::accumulate(ink.begin(), ink.end(), 0.0) / double(ink.size());
}

HatchStroke random_stroke(std::mt19937& rng, const StrokeStyle& style) {
  HatchStroke stroke;
  stroke.center_u = unit_float(rng);
  stroke.center_v = unit_float(rng);
  stroke.length_fraction = style.length_fraction *
                           (1.0f + style.length_jitter_fraction * (2.0f * unit_float(rng) - 1.0f));
  stroke.angle_radians = style.angle_jitter_radians * (2.0f * unit_float(rng) - 1.0f);
  return stroke;
}

double stroke_ink_gain(const CoverageImage& image, const HatchStroke& stroke, float width_texels) {
  double gain = 0.0;
  for_each_stroke_texel(image.size_texels, stroke, width_texels,
                        [&](std::size_t index, float coverage) {
                          gain += std::max(0.0f, coverage - image.ink[index]);
                        });
  return gain;
}

double draw_stroke(CoverageImage& image, const HatchStroke& stroke, float width_texels,
                   InkWindows* windows) {
  double gain = 0.0;
  for_each_stroke_texel(image.size_texels, stroke, width_texels,
                        [&](std::size_t index, float coverage) {
                          float& ink = image.ink[index];
                          if (coverage > ink) {
                            gain += coverage - ink;
                            if (windows != nullptr) windows->add(index, coverage - ink);
                            ink = coverage;
                          }
                        });
  return gain;
}

HatchStroke best_candidate_stroke(const CoverageImage& image, std::mt19937& rng,
                                  const StrokeStyle& style, int candidate_count) {
  HatchStroke best = random_stroke(rng, style);
  float best_score = mean_squared_gap(image, best);
  for (int i = 1; i < candidate_count; ++i) {
    const HatchStroke candidate = random_stroke(rng, style);
    const float score = mean_squared_gap(image, candidate);
    if (score > best_score) {
      best = candidate;
      best_score = score;
    }
  }
  return best;
}

HatchStroke balanced_candidate_stroke(const CoverageImage& image, const InkWindows& windows,
                                      std::mt19937& rng, const StrokeStyle& style,
                                      int candidate_count, float width_texels,
                                      float balance_weight) {
  // The ink a stroke across a quarter-tile window adds to it (a stroke's coverage sums to
  // about its width across).
  const double quantum = double(width_texels) * 4.0 / double(image.size_texels);
  std::vector<HatchStroke> candidates(std::size_t(std::max(candidate_count, 1)));
  std::vector<double> gaps(candidates.size()), weights(candidates.size());
  double widest_gap = 1e-6;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    candidates[i] = random_stroke(rng, style);
    weights[i] = shift_to_largest_weight(windows, candidates[i]);
    gaps[i] = std::sqrt(double(mean_squared_gap(image, candidates[i])));
    widest_gap = std::max(widest_gap, gaps[i]);
  }
  std::size_t best = 0;
  double best_score = -1e300;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const double score = gaps[i] / widest_gap + double(balance_weight) * weights[i] / quantum;
    if (score > best_score) {
      best = i;
      best_score = score;
    }
  }
  return candidates[best];
}

}  // namespace hatchlight::npr
