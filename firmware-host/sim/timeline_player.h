#pragma once
// Plays a timeline against a clock the caller supplies: give it the elapsed time, get the
// events that have come due. Pure, so tests need no sleeping; real-time pacing lives in the
// daemon's event loop.
#include <chrono>
#include <cstddef>
#include <optional>
#include <vector>

#include "sim/timeline.h"

namespace hatchlight::sim {

class TimelinePlayer {
 public:
  explicit TimelinePlayer(Timeline timeline);

  // Events with at <= elapsed not returned before, in timeline order.
  std::vector<TimelineEvent> due(std::chrono::nanoseconds elapsed);
  // When the next event comes due; std::nullopt once every event was returned.
  std::optional<std::chrono::nanoseconds> next_at() const;
  bool finished() const { return next_ >= timeline_.events.size(); }
  // Time of the last event: one pass lasts this long.
  std::chrono::nanoseconds duration() const;
  // Starts again from the first event (elapsed counts from the new start).
  void rewind() { next_ = 0; }

 private:
  Timeline timeline_;
  std::size_t next_ = 0;
};

}  // namespace hatchlight::sim
