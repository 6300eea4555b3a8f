#pragma once
// Runs work over an image in square tiles on every core. Tiles are handed out from a shared
// counter, so a slow tile (many shadow rays) does not hold the others up.
#include <functional>

namespace hatchlight::reference {

struct TileRect {
  int x_begin, y_begin, x_end, y_end;  // pixels, end exclusive
};

// Calls `work` once per tile, from std::thread::hardware_concurrency() threads; returns when
// all are done. `work` must not throw.
void for_each_tile(int width_px, int height_px, int tile_px,
                   const std::function<void(const TileRect&)>& work);

}  // namespace hatchlight::reference
