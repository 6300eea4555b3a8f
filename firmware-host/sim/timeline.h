#pragma once
// Sim timelines: scripted input for headless demos and tests, one event a line:
//
//   # seconds  input    event
//   0.000      knob0    +1        turn by signed detents
//   2.500      button0  press     (or release)
//
// Times are seconds from the start, non-decreasing. Pure: text in, events or an error out.
#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "control/util/result.h"
#include "mapping/input_event.h"
#include "mapping/source_error.h"

namespace hatchlight::sim {

struct TimelineEvent {
  std::chrono::nanoseconds at{0};  // since the timeline's start
  mapping::InputEvent event;
  int line = 0;  // where it came from, for log messages
  bool operator==(const TimelineEvent&) const = default;
};

struct Timeline {
  std::string file;
  std::vector<TimelineEvent> events;  // sorted by `at`
};

// A scripted demo is a few hundred lines; 16 MB is some 600 000 of them. A 300 MB file used to
// load into 1.8 GB; past the cap the file is refused unread.
inline constexpr std::size_t kMaxTimelineBytes = 16'000'000;
// Events held in memory (about 80 bytes each: 40 MB at the cap); short lines could otherwise fit
// two million into kMaxTimelineBytes. Past it the timeline is refused at the first line over.
inline constexpr std::size_t kMaxTimelineEvents = 500'000;

// `file` is used in error messages only.
control::Result<Timeline, mapping::SourceError> parse_timeline(std::string_view text,
                                                               const std::string& file);
control::Result<Timeline, mapping::SourceError> read_timeline(const std::string& path);

}  // namespace hatchlight::sim
