#include "reference/parallel_tiles.h"

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace hatchlight::reference {

void for_each_tile(int width_px, int height_px, int tile_px,
                   const std::function<void(const TileRect&)>& work) {
  const int columns = (width_px + tile_px - 1) / tile_px;
  const int rows = (height_px + tile_px - 1) / tile_px;
  const int tile_count = columns * rows;
  std::atomic<int> next{0};
  const auto worker = [&] {
    for (int tile = next++; tile < tile_count; tile = next++) {
      const int x = (tile % columns) * tile_px, y = (tile / columns) * tile_px;
      work(TileRect{x, y, std::min(x + tile_px, width_px), std::min(y + tile_px, height_px)});
    }
  };
  const int thread_count =
      std::clamp(int(std::thread::hardware_concurrency()), 1, std::max(1, tile_count));
  std::vector<std::jthread> threads;
  for (int i = 1; i < thread_count; ++i) threads.emplace_back(worker);
  worker();
}

}  // namespace hatchlight::reference
