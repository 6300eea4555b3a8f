#include "control/transport/line_reader.h"

namespace hatchlight::control {

LineReader::LineReader(std::size_t max_line_bytes) : max_line_bytes_(max_line_bytes) {}

void LineReader::feed(std::string_view bytes) { buffer_.append(bytes); }

std::optional<LineReader::Line> LineReader::next() {
  const std::size_t newline = buffer_.find('\n');
  if (discarding_) {
    if (newline == std::string::npos) {
      buffer_.clear();
      return std::nullopt;
    }
    buffer_.erase(0, newline + 1);
    discarding_ = false;
    return next();
  }
  if (newline == std::string::npos) {
    if (buffer_.size() < max_line_bytes_) return std::nullopt;
    // No '\n' within the limit: report now rather than buffer without bound.
    buffer_.clear();
    discarding_ = true;
    return Line{{}, true};
  }
  if (newline + 1 > max_line_bytes_) {
    buffer_.erase(0, newline + 1);
    return Line{{}, true};
  }
  Line line{buffer_.substr(0, newline), false};
  buffer_.erase(0, newline + 1);
  return line;
}

std::string LineReader::take_rest() { return std::exchange(buffer_, {}); }

}  // namespace hatchlight::control
