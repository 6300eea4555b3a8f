#include "control/transport/output_queue.h"

#include <algorithm>

namespace hatchlight::control {

void OutputQueue::append_line(std::string_view line) {
  // A chunk partly written keeps its size: appending would move bytes already sent.
  const bool fresh_chunk = chunks_.empty() || chunks_.back().payload ||
                           chunks_.back().bytes.size() + line.size() + 1 > kOutputChunkBytes;
  if (fresh_chunk) chunks_.push_back({});
  std::string& bytes = chunks_.back().bytes;
  bytes.append(line);
  bytes.push_back('\n');
  line_bytes_ += line.size() + 1;
}

void OutputQueue::append_payload(std::string_view header, std::span<const std::uint8_t> payload) {
  Chunk chunk{{}, true};
  chunk.bytes.reserve(header.size() + 1 + payload.size());
  chunk.bytes.append(header);
  chunk.bytes.push_back('\n');
  chunk.bytes.append(reinterpret_cast<const char*>(payload.data()), payload.size());
  payload_bytes_ += chunk.bytes.size();
  chunks_.push_back(std::move(chunk));
}

std::string_view OutputQueue::front() const {
  if (chunks_.empty()) return {};
  return std::string_view(chunks_.front().bytes).substr(front_sent_);
}

void OutputQueue::consume(std::size_t bytes) {
  while (bytes > 0 && !chunks_.empty()) {
    Chunk& chunk = chunks_.front();
    const std::size_t taken = std::min(bytes, chunk.bytes.size() - front_sent_);
    (chunk.payload ? payload_bytes_ : line_bytes_) -= taken;
    front_sent_ += taken;
    bytes -= taken;
    if (front_sent_ == chunk.bytes.size()) {
      chunks_.pop_front();
      front_sent_ = 0;
    }
  }
}

void OutputQueue::clear() {
  chunks_.clear();
  front_sent_ = line_bytes_ = payload_bytes_ = 0;
}

bool OutputQueue::at_message_boundary() const {
  if (chunks_.empty() || front_sent_ == 0) return true;
  const Chunk& chunk = chunks_.front();
  return !chunk.payload && chunk.bytes[front_sent_ - 1] == '\n';
}

}  // namespace hatchlight::control
