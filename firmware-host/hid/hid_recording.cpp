#include "hid/hid_recording.h"

#include <charconv>
#include <limits>
#include <sstream>

namespace hatchlight::hid {

namespace {

class LineContext {
 public:
  LineContext(const std::string& source, int line) : source_(source), line_(line) {}
  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw HidRecordingError(source_ + ":" + std::to_string(line_) + ": " + field + ": " + what);
  }

 private:
  const std::string& source_;
  int line_;
};

std::string without_leading_spaces(const std::string& text) {
  const auto first = text.find_first_not_of(' ');
  return first == std::string::npos ? std::string() : text.substr(first);
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream stream(text);
  std::vector<std::string> words;
  for (std::string word; stream >> word;) words.push_back(word);
  return words;
}

template <typename Number>
Number parse_number(const std::string& text, int base, const LineContext& ctx,
                    const std::string& field) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
  if (text.empty() || error != std::errc() || end != text.data() + text.size()) {
    ctx.fail(field, "expected a " + std::string(base == 16 ? "hex" : "decimal") + " number, got '" +
                        text + "'");
  }
  return value;
}

// "<len> <hex bytes...>" where len must match the number of bytes.
std::vector<std::uint8_t> parse_byte_list(const std::vector<std::string>& words, std::size_t first,
                                          const LineContext& ctx, const std::string& what) {
  if (words.size() <= first) ctx.fail(what + " length", "missing");
  const auto length = parse_number<std::size_t>(words[first], 10, ctx, what + " length");
  std::vector<std::uint8_t> bytes;
  for (std::size_t i = first + 1; i < words.size(); ++i) {
    const std::string field = what + " byte " + std::to_string(i - first);
    if (words[i].size() > 2) ctx.fail(field, "expected two hex digits, got '" + words[i] + "'");
    bytes.push_back(parse_number<std::uint8_t>(words[i], 16, ctx, field));
  }
  if (bytes.size() != length) {
    ctx.fail(what + " length",
             "says " + std::to_string(length) + " bytes, line has " + std::to_string(bytes.size()));
  }
  return bytes;
}

std::int64_t parse_timestamp(const std::string& text, const LineContext& ctx) {
  const auto dot = text.find('.');
  if (dot == std::string::npos || text.size() - dot - 1 != 6) {
    ctx.fail("timestamp", "expected <seconds>.<6-digit microseconds>, got '" + text + "'");
  }
  const auto seconds =
      parse_number<std::int64_t>(text.substr(0, dot), 10, ctx, "timestamp seconds");
  const auto micros =
      parse_number<std::int64_t>(text.substr(dot + 1), 10, ctx, "timestamp microseconds");
  // A recording spans seconds to days; anything that would overflow microseconds is corrupt.
  constexpr std::int64_t kMaxSeconds = std::numeric_limits<std::int64_t>::max() / 1'000'000 - 1;
  if (seconds < 0 || seconds > kMaxSeconds) {
    ctx.fail("timestamp seconds", "out of range: '" + text.substr(0, dot) + "'");
  }
  return seconds * 1'000'000 + micros;
}

}  // namespace

HidRecording read_hid_recording(std::istream& in, const std::string& source_name) {
  HidRecording recording;
  bool have_descriptor = false;
  int line_number = 0;
  for (std::string text; std::getline(in, text);) {
    ++line_number;
    const LineContext ctx(source_name, line_number);
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty() || text[0] == '#') continue;
    if (text.size() < 2 || text[1] != ':')
      ctx.fail("tag", "expected '<letter>: ...', got '" + text + "'");
    const char tag = text[0];
    const std::string rest = text.substr(2);
    const auto words = split_words(rest);
    switch (tag) {
      case 'R':
        if (have_descriptor) ctx.fail("R", "second report descriptor (one device per file)");
        recording.report_descriptor = parse_byte_list(words, 0, ctx, "descriptor");
        have_descriptor = true;
        break;
      case 'N':
        recording.name = without_leading_spaces(rest);
        break;
      case 'P':
        recording.physical_path = words.empty() ? "" : words[0];
        break;
      case 'I':
        if (words.size() != 3)
          ctx.fail("I",
                   "expected '<bus> <vid> <pid>', got " + std::to_string(words.size()) + " fields");
        recording.bus = parse_number<std::uint32_t>(words[0], 16, ctx, "bus");
        recording.vendor_id = parse_number<std::uint16_t>(words[1], 16, ctx, "vendor id");
        recording.product_id = parse_number<std::uint16_t>(words[2], 16, ctx, "product id");
        break;
      case 'D':
        if (words.size() != 1 || words[0] != "0")
          ctx.fail("D", "only single-device recordings (D: 0) are supported");
        break;
      case 'E': {
        if (words.empty()) ctx.fail("timestamp", "missing");
        if (recording.reports.size() == kMaxHidRecordingReports) {
          ctx.fail("E", "more than " + std::to_string(kMaxHidRecordingReports) +
                            " reports; at most that many in a recording");
        }
        RecordedReport report;
        report.t_us = parse_timestamp(words[0], ctx);
        report.bytes = parse_byte_list(words, 1, ctx, "report");
        report.source_line = line_number;
        recording.reports.push_back(std::move(report));
        break;
      }
      default:
        ctx.fail("tag", std::string("unknown tag '") + tag + "'");
    }
  }
  if (!have_descriptor) throw HidRecordingError(source_name + ": no 'R:' report descriptor line");
  return recording;
}

}  // namespace hatchlight::hid
