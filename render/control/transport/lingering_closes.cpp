#include "control/transport/lingering_closes.h"

#include <algorithm>
#include <cerrno>

#include <sys/socket.h>

namespace hatchlight::control {

namespace {

// Bytes read and dropped per lingering connection per service(), so a peer that keeps
// sending costs bounded work until its linger ends.
constexpr std::size_t kDrainBudgetBytes = 64u << 10;

// True when the peer is done: end of file or an error other than "nothing to read now".
bool drain(int fd) {
  char buffer[8192];
  for (std::size_t drained = 0; drained < kDrainBudgetBytes;) {
    const ssize_t n = recv(fd, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n > 0) {
      drained += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    return !(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK));
  }
  return false;
}

}  // namespace

LingeringCloses::LingeringCloses(std::chrono::milliseconds linger, std::size_t max_connections)
    : linger_ns_(static_cast<std::uint64_t>(std::chrono::nanoseconds(linger).count())),
      max_connections_(max_connections) {}

void LingeringCloses::close_after(UniqueFd fd, std::string_view last_line, std::uint64_t now_ns) {
  if (!last_line.empty()) {
    [[maybe_unused]] ssize_t sent =
        send(fd.get(), last_line.data(), last_line.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  }
  shutdown(fd.get(), SHUT_WR);
  if (max_connections_ == 0) return;
  if (closing_.size() >= max_connections_) closing_.pop_front();
  closing_.push_back({std::move(fd), now_ns + linger_ns_});
}

void LingeringCloses::append_poll_fds(std::vector<pollfd>& fds) const {
  for (const Closing& entry : closing_) fds.push_back({entry.fd.get(), POLLIN, 0});
}

void LingeringCloses::service(const std::vector<pollfd>& fds, std::uint64_t now_ns) {
  for (const pollfd& ready : fds) {
    if (ready.revents == 0) continue;
    auto it = std::find_if(closing_.begin(), closing_.end(),
                           [&](const Closing& entry) { return entry.fd.get() == ready.fd; });
    if (it != closing_.end() && ((ready.revents & POLLNVAL) || drain(it->fd.get()))) {
      it->deadline_ns = 0;  // the peer is done: close now
    }
  }
  std::erase_if(closing_, [now_ns](const Closing& entry) { return entry.deadline_ns <= now_ns; });
}

std::optional<std::uint64_t> LingeringCloses::ns_until_next_close(std::uint64_t now_ns) const {
  if (closing_.empty()) return std::nullopt;
  const std::uint64_t soonest = closing_.front().deadline_ns;
  return soonest > now_ns ? soonest - now_ns : 0;
}

}  // namespace hatchlight::control
