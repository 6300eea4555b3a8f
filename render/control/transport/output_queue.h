#pragma once
// One client's unsent replies. Pure (the server writes front() and reports what went out), so
// the accounting is testable without sockets. Reply lines are gathered into chunks of at most
// kOutputChunkBytes and a screenshot (header line and PNG) is a chunk of its own; a chunk is
// freed as soon as it is written whole, so a client that reads steadily never makes the
// queue hold more than one chunk of replies it already has.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <string>
#include <string_view>

namespace hatchlight::control {

// Reply lines per chunk: 64 KiB is a few hundred replies, so the chunk count stays small and
// written replies are released in pieces of at most this size.
inline constexpr std::size_t kOutputChunkBytes = 64u << 10;

class OutputQueue {
 public:
  void append_line(std::string_view line);  // `line` without its '\n'
  // A png reply: `header` (without its '\n') and then exactly the payload's bytes.
  void append_payload(std::string_view header, std::span<const std::uint8_t> payload);

  std::string_view front() const;   // the next bytes to write; empty when nothing is pending
  void consume(std::size_t bytes);  // `bytes` of front() were written
  void clear();

  bool empty() const { return chunks_.empty(); }
  std::size_t line_bytes() const { return line_bytes_; }        // unsent bytes of reply lines
  std::size_t payload_bytes() const { return payload_bytes_; }  // unsent bytes of png replies
  // Memory held: the unsent bytes and the written part of the chunk being written.
  std::size_t held_bytes() const { return line_bytes_ + payload_bytes_ + front_sent_; }
  // No reply is half written, so another line may be written next (e.g. a last error line).
  bool at_message_boundary() const;

 private:
  struct Chunk {
    std::string bytes;
    bool payload = false;  // a png reply, else reply lines
  };
  std::deque<Chunk> chunks_;
  std::size_t front_sent_ = 0;  // bytes of chunks_.front() already written
  std::size_t line_bytes_ = 0;
  std::size_t payload_bytes_ = 0;
};

}  // namespace hatchlight::control
