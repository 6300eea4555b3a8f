#pragma once
// Splits a byte stream into lines of bounded length. Pure: the socket code feeds it whatever
// read() returned. An over-long line is reported once and then skipped up to its '\n', so a
// misbehaving peer costs bounded memory and the connection stays usable.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace hatchlight::control {

class LineReader {
 public:
  struct Line {
    std::string text;       // without the '\n'; empty when too_long
    bool too_long = false;  // the line exceeded the limit and was discarded
  };

  explicit LineReader(std::size_t max_line_bytes);  // limit includes the '\n'

  void feed(std::string_view bytes);
  // The next complete line, or std::nullopt until more bytes arrive.
  std::optional<Line> next();
  // Bytes after the last complete line (a partial line), for handing over to a payload reader.
  std::string take_rest();
  std::size_t buffered() const { return buffer_.size(); }

 private:
  std::size_t max_line_bytes_;
  std::string buffer_;
  bool discarding_ = false;  // inside an over-long line, dropping bytes until '\n'
};

}  // namespace hatchlight::control
