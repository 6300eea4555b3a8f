#include "gpio/edge_reorder_buffer.h"

#include <algorithm>

namespace hatchlight::gpio {

std::vector<EdgeEvent> EdgeReorderBuffer::push(const EdgeEvent& event) {
  if (newest_t_ns_ != INT64_MIN && event.t_ns < newest_t_ns_ - window_ns_) {
    std::vector<EdgeEvent> released = flush();
    released.push_back(event);
    newest_t_ns_ = event.t_ns;
    return released;
  }
  const auto later =
      std::upper_bound(held_.begin(), held_.end(), event.t_ns,
                       [](std::int64_t t, const EdgeEvent& held) { return t < held.t_ns; });
  held_.insert(later, event);
  newest_t_ns_ = std::max(newest_t_ns_, event.t_ns);
  return release_until(newest_t_ns_);
}

std::vector<EdgeEvent> EdgeReorderBuffer::release_until(std::int64_t now_ns) {
  const std::int64_t cutoff = now_ns - window_ns_;
  const auto end = std::find_if(held_.begin(), held_.end(),
                                [cutoff](const EdgeEvent& e) { return e.t_ns > cutoff; });
  std::vector<EdgeEvent> released(held_.begin(), end);
  held_.erase(held_.begin(), end);
  return released;
}

std::vector<EdgeEvent> EdgeReorderBuffer::flush() {
  std::vector<EdgeEvent> released;
  released.swap(held_);
  return released;
}

std::optional<std::int64_t> EdgeReorderBuffer::next_release_ns() const {
  if (held_.empty()) return std::nullopt;
  return held_.front().t_ns + window_ns_;
}

}  // namespace hatchlight::gpio
