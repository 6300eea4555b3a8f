#pragma once
// Restores time order among edges that arrive slightly out of order. Near-coincident
// A and B edges can be delivered swapped (separate kernel queues, a recorder merging
// two files); fed to the decoder in arrival order they would read as a reversal.
// Each edge is held until an edge `window_ns` newer has been seen, or the caller's
// clock passes it, and released in timestamp order. An edge that arrives later than the
// window cannot be put back in place: it is released after every held edge (they came first),
// and the buffer's clock restarts from it. So one far timestamp, ahead or behind, keeps the
// arrival order around it (no step lost) and does not stop the reordering of the edges after
// it; before, a far-ahead edge was held to the end while every later edge overtook it.
#include <cstdint>
#include <optional>
#include <vector>

#include "gpio/edge_event.h"

namespace hatchlight::gpio {

class EdgeReorderBuffer {
 public:
  explicit EdgeReorderBuffer(std::int64_t window_ns) : window_ns_(window_ns) {}

  // Takes one edge; returns the edges now older than the window, oldest first (or, for a late
  // edge, every held edge and then it).
  std::vector<EdgeEvent> push(const EdgeEvent& event);
  // Releases the edges with t_ns <= now_ns - window (for a live clock).
  std::vector<EdgeEvent> release_until(std::int64_t now_ns);
  // When release_until() next has an edge to give, if one is held.
  std::optional<std::int64_t> next_release_ns() const;
  // Releases everything (end of a trace).
  std::vector<EdgeEvent> flush();

 private:
  std::int64_t window_ns_;
  std::vector<EdgeEvent> held_;  // sorted by t_ns, ties in arrival order; a handful at most
  std::int64_t newest_t_ns_ = INT64_MIN;
};

}  // namespace hatchlight::gpio
