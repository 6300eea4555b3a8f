#include "sim/timeline_player.h"

namespace hatchlight::sim {

TimelinePlayer::TimelinePlayer(Timeline timeline) : timeline_(std::move(timeline)) {}

std::vector<TimelineEvent> TimelinePlayer::due(std::chrono::nanoseconds elapsed) {
  std::vector<TimelineEvent> events;
  while (next_ < timeline_.events.size() && timeline_.events[next_].at <= elapsed) {
    events.push_back(timeline_.events[next_++]);
  }
  return events;
}

std::optional<std::chrono::nanoseconds> TimelinePlayer::next_at() const {
  if (finished()) return std::nullopt;
  return timeline_.events[next_].at;
}

std::chrono::nanoseconds TimelinePlayer::duration() const {
  return timeline_.events.empty() ? std::chrono::nanoseconds{0} : timeline_.events.back().at;
}

}  // namespace hatchlight::sim
