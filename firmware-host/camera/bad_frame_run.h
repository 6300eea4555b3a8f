#pragma once
// A run of bad camera frames is said once, when it starts, and its length when a good frame
// ends it: a failing sensor at 30 frames a second must not flood the journal.
#include <cstdint>
#include <optional>

namespace hatchlight::camera {

class BadFrameRun {
 public:
  // A frame was dropped: true when it starts a run (the caller says why).
  bool dropped() { return ++length_ == 1; }
  // A good frame: the length of the run it ends, if it ends one (the caller says so).
  std::optional<std::int64_t> good() {
    const std::int64_t ended = length_;
    length_ = 0;
    if (ended == 0) return std::nullopt;
    return ended;
  }

 private:
  std::int64_t length_ = 0;
};

}  // namespace hatchlight::camera
