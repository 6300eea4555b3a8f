#pragma once
// Notices a camera that stops delivering good frames and its return, so each is reported once
// (a kiosk log says "lost" once, not thirty times a second) while the light stays where the
// last good frame put it. Pure: times in, transitions out.
#include <cstdint>
#include <optional>

namespace hatchlight::camera {

class FeedWatchdog {
 public:
  enum class Change { Lost, Regained };

  // `now_ns`: when watching starts (the first frame is due within the timeout from then).
  FeedWatchdog(std::int64_t timeout_ns, std::int64_t now_ns);
  // A good frame arrived at `now_ns`: Regained when the feed was lost.
  std::optional<Change> good_frame(std::int64_t now_ns);
  // Time passed with no good frame: Lost once the timeout has run out.
  std::optional<Change> check(std::int64_t now_ns);
  bool live() const { return !lost_; }
  // When check() next has something to decide; nullopt while lost.
  std::optional<std::int64_t> deadline_ns() const;

 private:
  std::int64_t timeout_ns_;
  std::int64_t last_good_ns_;
  bool lost_ = false;
};

}  // namespace hatchlight::camera
