#include "sim/timeline.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <system_error>

#include "control/util/input_file.h"

namespace hatchlight::sim {

namespace {

using mapping::InputEvent;
using mapping::SourceError;

// The longest timeline we accept: a day. Guards the seconds -> nanoseconds conversion.
constexpr double kMaxSeconds = 86400.0;

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t pos = 0;
  while (true) {
    const std::size_t start = line.find_first_not_of(" \t\r", pos);
    if (start == std::string_view::npos) break;
    const std::size_t end = std::min(line.find_first_of(" \t\r", start), line.size());
    fields.push_back(line.substr(start, end - start));
    pos = end;
  }
  return fields;
}

bool valid_input_name(std::string_view name) {
  if (name.empty()) return false;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

// "+3" or "-1": an explicit sign, so a turn cannot be mistaken for a time or a typo.
std::optional<std::int64_t> parse_detents(std::string_view text) {
  if (text.size() < 2 || (text[0] != '+' && text[0] != '-')) return std::nullopt;
  std::int64_t magnitude = 0;
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data() + 1, end, magnitude);
  if (ec != std::errc() || ptr != end || magnitude <= 0) return std::nullopt;
  return text[0] == '-' ? -magnitude : magnitude;
}

}  // namespace

control::Result<Timeline, SourceError> parse_timeline(std::string_view text,
                                                      const std::string& file) {
  Timeline timeline{file, {}};
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) {
      line = line.substr(0, hash);
    }
    const std::vector<std::string_view> fields = split_fields(line);
    if (fields.empty()) continue;
    const auto error = [&](std::string field, std::string message) {
      return SourceError{file, line_number, std::move(field), std::move(message)};
    };
    if (timeline.events.size() == kMaxTimelineEvents) {
      return error("events", "more than " + std::to_string(kMaxTimelineEvents) +
                                 " events; at most that many in a timeline");
    }
    if (fields.size() != 3) {
      return error("line", "expected 'SECONDS INPUT EVENT', got " + std::to_string(fields.size()) +
                               " fields");
    }

    double seconds = 0.0;
    const char* time_end = fields[0].data() + fields[0].size();
    auto [time_ptr, time_ec] = std::from_chars(fields[0].data(), time_end, seconds);
    if (time_ec != std::errc() || time_ptr != time_end || !std::isfinite(seconds) ||
        seconds < 0.0 || seconds > kMaxSeconds) {
      return error("time", "expected seconds from the start (0 to 86400), got '" +
                               std::string(fields[0]) + "'");
    }
    const std::chrono::nanoseconds at{std::llround(seconds * 1e9)};
    if (!timeline.events.empty() && at < timeline.events.back().at) {
      return error("time", "goes back in time (previous event at line " +
                               std::to_string(timeline.events.back().line) + ")");
    }

    if (!valid_input_name(fields[1])) {
      return error("input", "expected a name like knob0, got '" + std::string(fields[1]) + "'");
    }
    InputEvent event{std::string(fields[1]), InputEvent::Kind::Turn, 0};
    const std::string_view what = fields[2];
    if (what == "press") {
      event.kind = InputEvent::Kind::Press;
    } else if (what == "release") {
      event.kind = InputEvent::Kind::Release;
    } else if (std::optional<std::int64_t> detents = parse_detents(what)) {
      event.detents = *detents;
    } else {
      return error("event", "expected press, release or signed detents like +1 / -3, got '" +
                                std::string(what) + "'");
    }
    timeline.events.push_back({at, std::move(event), line_number});
  }
  return timeline;
}

control::Result<Timeline, SourceError> read_timeline(const std::string& path) {
  auto text = util::read_input_file(path, kMaxTimelineBytes, "a timeline");
  if (!text) return text.error();
  return parse_timeline(text.value(), path);
}

}  // namespace hatchlight::sim
