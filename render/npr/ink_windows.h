#pragma once
// The mean ink of windows a fraction of a tonal art map's tile across, kept while one level of
// one tone is filled, so each new stroke's ink goes where the windows fall short of the tone's
// target and its gap where they have ink to spare. A cube's face fitted to 1 m shows a quarter
// to a half of a tile (issue 14), so its mean ink is that window's, not the tile's. Pure CPU;
// no GL.
#include <array>
#include <cstddef>
#include <vector>

namespace hatchlight::npr {

// Window sides, as divisors of the tile's side: a quarter and a half of the tile across.
inline constexpr std::array<int, 2> kInkWindowTileDivisors = {4, 2};

class InkWindows {
 public:
  // Ink is summed over square blocks, blocks_per_side of them across the image (the image's
  // size and blocks_per_side powers of two, as the tonal art map's levels are; blocks_per_side
  // at least 4 and at most the size); windows slide a block at a time and wrap.
  InkWindows(int size_texels, int blocks_per_side);

  // Adds ink (coverage) to the block holding texel `texel_index` (row-major [y * size + x],
  // as CoverageImage).
  void add(std::size_t texel_index, double ink);

  // Recomputes every block's weight for target_ink (below).
  void update(double target_ink);

  int blocks_per_side() const { return blocks_; }
  // Per block, summed over the window sides: the mean shortfall (target - mean ink; negative
  // where there is ink to spare) of the windows that hold it. Ink added there lowers the
  // windows' summed squared error in proportion: the gradient of that error. As of the last
  // update().
  double block_weight(int block_x, int block_y) const {
    return weight_[std::size_t(block_y) * std::size_t(blocks_) + std::size_t(block_x)];
  }

 private:
  int size_texels_;
  int blocks_;
  int block_texels_;
  int size_shift_ = 0;             // log2(size_texels_)
  int block_shift_ = 0;            // log2(block_texels_)
  std::vector<double> block_ink_;  // [by * blocks + bx]
  std::vector<double> weight_;     // [by * blocks + bx]
  // update()'s scratch, kept so that it allocates nothing: update runs after every stroke.
  std::vector<double> rows_, shortfall_, holding_;
};

}  // namespace hatchlight::npr
