#pragma once
// Sim timelines: scripted input for headless demos and tests, one event a line:
//
//   # seconds  input    event
//   0.000      knob0    +1        turn by signed detents
//   2.500      button0  press     (or release)
//
// Times are seconds from the start, non-decreasing. Pure: text in, events or an error out.
#include <chrono>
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

// `file` is used in error messages only.
control::Result<Timeline, mapping::SourceError> parse_timeline(std::string_view text,
                                                               const std::string& file);
control::Result<Timeline, mapping::SourceError> read_timeline(const std::string& path);

}  // namespace hatchlight::sim
