#include "gpio/gpio_trace.h"

#include <charconv>
#include <sstream>

namespace hatchlight::gpio {

namespace {

class LineContext {
 public:
  LineContext(const std::string& source, int line_number) : source_(source), line_(line_number) {}
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw GpioTraceError(source_ + ":" + std::to_string(line_) + ": " + field + ": " + what);
  }

 private:
  const std::string& source_;
  int line_;
};

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> words;
  for (std::string word; stream >> word;) words.push_back(word);
  return words;
}

bool parse_level(const std::string& text, bool& level) {
  if (text == "0" || text == "1") {
    level = text == "1";
    return true;
  }
  return false;
}

void parse_init(const std::vector<std::string>& words, LineLevels& levels, const LineContext& ctx) {
  for (std::size_t i = 1; i < words.size(); ++i) {
    const std::string& word = words[i];
    const auto eq = word.find('=');
    const std::string name = word.substr(0, eq);
    bool* target = name == "A"    ? &levels.a
                   : name == "B"  ? &levels.b
                   : name == "SW" ? &levels.sw
                                  : nullptr;
    if (target == nullptr) ctx.fail("init", "expected A=, B= or SW=, got '" + word + "'");
    if (eq == std::string::npos || !parse_level(word.substr(eq + 1), *target)) {
      ctx.fail("init " + name, "level must be 0 or 1, got '" + word + "'");
    }
  }
}

EdgeEvent parse_event(const std::vector<std::string>& words, const LineContext& ctx) {
  if (words.size() != 3) {
    ctx.fail("event", "expected '<t_ns> <A|B|SW> <rising|falling>', got " +
                          std::to_string(words.size()) + " fields");
  }
  EdgeEvent event;
  const std::string& t = words[0];
  const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), event.t_ns);
  if (error != std::errc() || end != t.data() + t.size() || event.t_ns < 0) {
    ctx.fail("t_ns", "expected a non-negative integer, got '" + t + "'");
  }
  const std::string& line = words[1];
  if (line == "A") {
    event.line = EncoderLine::a;
  } else if (line == "B") {
    event.line = EncoderLine::b;
  } else if (line == "SW") {
    event.line = EncoderLine::sw;
  } else {
    ctx.fail("line", "expected A, B or SW, got '" + line + "'");
  }
  const std::string& edge = words[2];
  if (edge == "rising") {
    event.edge = Edge::rising;
  } else if (edge == "falling") {
    event.edge = Edge::falling;
  } else {
    ctx.fail("edge", "expected rising or falling, got '" + edge + "'");
  }
  return event;
}

}  // namespace

GpioTrace parse_gpio_trace(std::istream& in, const std::string& source_name) {
  GpioTrace trace;
  int init_line = 0;
  // Per encoder line (A, B, SW): the file line and time of its latest edge.
  struct LatestEdge {
    int file_line = 0;
    std::int64_t t_ns = 0;
  };
  LatestEdge latest[3];
  int line_number = 0;
  for (std::string text; std::getline(in, text);) {
    ++line_number;
    const LineContext ctx(source_name, line_number);
    const auto words = split_words(text.substr(0, text.find('#')));
    if (words.empty()) continue;
    if (words[0] == "init") {
      if (!trace.events.empty()) ctx.fail("init", "must come before the first event");
      if (init_line != 0) {
        ctx.fail("init", "a second init line (the first is line " + std::to_string(init_line) +
                             "); give all start levels on one");
      }
      init_line = line_number;
      parse_init(words, trace.initial, ctx);
      continue;
    }
    if (trace.events.size() == kMaxGpioTraceEvents) {
      ctx.fail("event", "more than " + std::to_string(kMaxGpioTraceEvents) +
                            " events; at most that many in a trace");
    }
    const EdgeEvent event = parse_event(words, ctx);
    LatestEdge& previous = latest[static_cast<int>(event.line)];
    if (previous.file_line != 0 && event.t_ns < previous.t_ns) {
      ctx.fail("t_ns", std::to_string(event.t_ns) + " is earlier than the " + words[1] +
                           " edge before it (line " + std::to_string(previous.file_line) + ", " +
                           std::to_string(previous.t_ns) +
                           "); one line's edges must be in time order");
    }
    previous = {line_number, event.t_ns};
    trace.events.push_back(event);
  }
  return trace;
}

}  // namespace hatchlight::gpio
