#pragma once
// Connections being closed gracefully, so the peer reads the last line it was sent: the line
// goes out, the write side is shut (the peer reads the line, then end of file) and whatever
// the peer still sends is read and thrown away until it closes or the linger time passes.
// Closing at once with the peer's request unread would make the kernel reset the connection:
// the peer would see ECONNRESET instead of the line.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <string_view>
#include <vector>

#include <poll.h>

#include "control/util/unique_fd.h"

namespace hatchlight::control {

class LingeringCloses {
 public:
  // At most `max_connections` at once: past it the oldest is closed at once.
  LingeringCloses(std::chrono::milliseconds linger, std::size_t max_connections);

  // Sends `last_line` (with its '\n'; best effort, skipped when empty) and starts the linger.
  void close_after(UniqueFd fd, std::string_view last_line, std::uint64_t now_ns);
  void append_poll_fds(std::vector<pollfd>& fds) const;
  // Drains the ready entries of `fds` that are ours; closes those whose peer closed or whose
  // time is up.
  void service(const std::vector<pollfd>& fds, std::uint64_t now_ns);
  // Nanoseconds until the next linger ends; none when nothing lingers.
  std::optional<std::uint64_t> ns_until_next_close(std::uint64_t now_ns) const;
  std::size_t size() const { return closing_.size(); }

 private:
  struct Closing {
    UniqueFd fd;
    std::uint64_t deadline_ns;
  };
  std::uint64_t linger_ns_;
  std::size_t max_connections_;
  std::deque<Closing> closing_;  // oldest first: deadlines ascend
};

}  // namespace hatchlight::control
