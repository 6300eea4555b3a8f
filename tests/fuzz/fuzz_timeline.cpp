// Sim timelines: parsed (events sorted by time) or rejected with a SourceError.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "sim/timeline.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  auto timeline = hatchlight::sim::parse_timeline(text, "fuzz.timeline");
  if (timeline) {
    const auto& events = timeline.value().events;
    for (std::size_t i = 1; i < events.size(); ++i) {
      if (events[i].at < events[i - 1].at) std::abort();
    }
  }
  return 0;
}
