#include "camera/feed_watchdog.h"

namespace hatchlight::camera {

FeedWatchdog::FeedWatchdog(std::int64_t timeout_ns, std::int64_t now_ns)
    : timeout_ns_(timeout_ns), last_good_ns_(now_ns) {}

std::optional<FeedWatchdog::Change> FeedWatchdog::good_frame(std::int64_t now_ns) {
  last_good_ns_ = now_ns;
  if (!lost_) return std::nullopt;
  lost_ = false;
  return Change::Regained;
}

std::optional<FeedWatchdog::Change> FeedWatchdog::check(std::int64_t now_ns) {
  if (lost_ || now_ns - last_good_ns_ < timeout_ns_) return std::nullopt;
  lost_ = true;
  return Change::Lost;
}

std::optional<std::int64_t> FeedWatchdog::deadline_ns() const {
  if (lost_) return std::nullopt;
  return last_good_ns_ + timeout_ns_;
}

}  // namespace hatchlight::camera
