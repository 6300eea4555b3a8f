#include "npr/ink_windows.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

namespace hatchlight::npr {
namespace {

// n is a power of two (the constructor checks), so the mask wraps negative indices too.
int wrap_block(int index, int blocks) { return index & (blocks - 1); }

// Sums of `w` consecutive blocks of `field` (n x n, wrapping) along x then along y into `out`:
// entry (bx, by) sums the blocks from (bx + first, by + first) on, `first` blocks away (may be
// < 0). `rows` is scratch; both are field's size. Called after every stroke, so nothing is
// allocated here.
void window_sums(const std::vector<double>& field, int n, int w, int first,
                 std::vector<double>& rows, std::vector<double>& out) {
  auto at = [n](const std::vector<double>& image, int x, int y) {
    return image[std::size_t(wrap_block(y, n)) * std::size_t(n) + std::size_t(wrap_block(x, n))];
  };
  for (int by = 0; by < n; ++by) {
    double sum = 0.0;
    for (int i = 0; i < w; ++i) sum += at(field, first + i, by);
    for (int bx = 0; bx < n; ++bx) {
      rows[std::size_t(by) * n + bx] = sum;
      sum += at(field, bx + first + w, by) - at(field, bx + first, by);
    }
  }
  for (int bx = 0; bx < n; ++bx) {
    double sum = 0.0;
    for (int i = 0; i < w; ++i) sum += at(rows, bx, first + i);
    for (int by = 0; by < n; ++by) {
      out[std::size_t(by) * n + bx] = sum;
      sum += at(rows, bx, by + first + w) - at(rows, bx, by + first);
    }
  }
}

}  // namespace

InkWindows::InkWindows(int size_texels, int blocks_per_side)
    : size_texels_(size_texels),
      blocks_(blocks_per_side),
      block_texels_(blocks_per_side > 0 ? size_texels / blocks_per_side : 0) {
  if (blocks_per_side < 4 || !std::has_single_bit(unsigned(blocks_per_side)) ||
      !std::has_single_bit(unsigned(size_texels)) || size_texels < blocks_per_side)
    throw std::invalid_argument(
        "ink windows: the size and blocks_per_side must be powers of two, blocks_per_side at "
        "least 4 and no more than the size");
  size_shift_ = std::countr_zero(unsigned(size_texels));
  block_shift_ = std::countr_zero(unsigned(block_texels_));
  block_ink_.assign(std::size_t(blocks_) * std::size_t(blocks_), 0.0);
  weight_.assign(block_ink_.size(), 0.0);
  rows_.assign(block_ink_.size(), 0.0);
  shortfall_.assign(block_ink_.size(), 0.0);
  holding_.assign(block_ink_.size(), 0.0);
}

void InkWindows::add(std::size_t texel_index, double ink) {
  // Shifts, not divisions: this runs for every texel a stroke inks.
  const std::size_t x = texel_index & (std::size_t(size_texels_) - 1);
  const std::size_t y = texel_index >> size_shift_;
  block_ink_[(y >> block_shift_) * std::size_t(blocks_) + (x >> block_shift_)] += ink;
}

void InkWindows::update(double target_ink) {
  std::fill(weight_.begin(), weight_.end(), 0.0);
  for (const int divisor : kInkWindowTileDivisors) {
    const int w = std::max(1, blocks_ / divisor);
    const double window_texels = double(w * block_texels_) * double(w * block_texels_);
    // Shortfall of the window whose lower corner is each block ...
    window_sums(block_ink_, blocks_, w, 0, rows_, shortfall_);
    for (double& sum : shortfall_) sum = target_ink - sum / window_texels;
    // ... and its mean over the windows holding each block: corners from w - 1 blocks before.
    window_sums(shortfall_, blocks_, w, 1 - w, rows_, holding_);
    for (std::size_t i = 0; i < weight_.size(); ++i) weight_[i] += holding_[i] / double(w * w);
  }
}

}  // namespace hatchlight::npr
