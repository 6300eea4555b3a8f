#include "control/transport/server.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <limits>
#include <system_error>

#include <grp.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "control/transport/line_reader.h"
#include "control/transport/output_queue.h"
#include "control/transport/peer_policy.h"
#include "control/util/monotonic_clock.h"
#include "control/transport/rate_limiter.h"
#include "control/transport/unix_address.h"

namespace hatchlight::control {

namespace {

constexpr int kListenBacklog = 16;
// Bytes read from one client per service() call, so one chatty client cannot starve the frame.
constexpr std::size_t kReadBudget = 256u << 10;

[[noreturn]] void throw_errno(int error, const std::string& what) {
  throw std::system_error(error, std::generic_category(), what);
}

sockaddr_un address_or_throw(const std::string& path) {
  Result<sockaddr_un> address = unix_address(path);
  if (!address) throw_errno(ENAMETOOLONG, address.error().message);
  return address.value();
}

// Removes a socket file nobody listens on (left by a crashed renderer); refuses a live one
// or a file that is not a socket.
void remove_stale_socket(const std::string& path, const sockaddr_un& address) {
  struct stat info {};
  if (lstat(path.c_str(), &info) != 0) return;  // nothing there
  if (!S_ISSOCK(info.st_mode)) throw_errno(EEXIST, path + " exists and is not a socket");
  UniqueFd probe(socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0));
  if (probe.valid() &&
      connect(probe.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) {
    throw_errno(EADDRINUSE, path + ": another renderer is listening");
  }
  spdlog::info("control: removing stale socket {}", path);
  if (unlink(path.c_str()) != 0 && errno != ENOENT) throw_errno(errno, "unlink " + path);
}

std::vector<gid_t> supplementary_groups(uid_t uid, gid_t gid) {
  passwd entry{};
  passwd* found = nullptr;
  std::vector<char> buffer(16384);
  if (getpwuid_r(uid, &entry, buffer.data(), buffer.size(), &found) != 0 || !found) return {};
  int count = 64;
  std::vector<gid_t> groups(static_cast<std::size_t>(count));
  if (getgrouplist(found->pw_name, gid, groups.data(), &count) < 0) {
    groups.resize(static_cast<std::size_t>(count));
    if (getgrouplist(found->pw_name, gid, groups.data(), &count) < 0) return {};
  }
  groups.resize(static_cast<std::size_t>(count));
  return groups;
}

struct PeerCheck {
  bool allowed = false;
  bool privileged = false;  // root or our own uid: always gets a slot
  std::string who;          // "uid 1000 pid 42", for the log and the refusal
};

PeerCheck check_peer(int fd, std::optional<gid_t> allowed_gid) {
  ucred credentials{};
  socklen_t length = sizeof credentials;
  if (getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &credentials, &length) != 0) {
    return {false, false, "unknown peer"};
  }
  PeerCheck check{
      false, peer_privileged(credentials.uid, geteuid()),
      "uid " + std::to_string(credentials.uid) + " pid " + std::to_string(credentials.pid)};
  PeerIdentity peer{credentials.uid, credentials.gid, {}};
  check.allowed = peer_allowed(peer, geteuid(), allowed_gid);
  if (!check.allowed && allowed_gid) {
    const std::vector<gid_t> groups = supplementary_groups(credentials.uid, credentials.gid);
    peer.groups = groups;
    check.allowed = peer_allowed(peer, geteuid(), allowed_gid);
  }
  return check;
}

std::string error_line(std::uint64_t seq, const Error& error) {
  return encode_reply(Reply::failure(seq, error)) + "\n";
}

std::uint64_t to_ns(std::chrono::milliseconds duration) {
  return static_cast<std::uint64_t>(std::chrono::nanoseconds(duration).count());
}

}  // namespace

struct ControlServer::Client {
  Client(ClientId id, UniqueFd fd, bool privileged, const ServerOptions& options,
         std::uint64_t now_ns)
      : id(id),
        fd(std::move(fd)),
        privileged(privileged),
        limiter(options.rate_per_second, options.rate_burst, now_ns),
        last_request_ns(now_ns) {}

  ClientId id;
  UniqueFd fd;
  bool privileged;
  LineReader lines{kMaxLineBytes};
  OutputQueue output;  // replies not yet written
  RateLimiter limiter;
  std::uint64_t last_request_ns;  // its last complete line, else when it connected
  // When it last took a byte of its replies, or its replies last began to wait: stalled past
  // options.write_stall.
  std::uint64_t output_progress_ns = 0;
  // A screenshot from its request until its reply is written whole (one at a time).
  std::optional<std::uint64_t> screenshot_seq;
  bool screenshot_answered = false;  // its png reply is queued in `output`
  bool dead = false;
  std::string last_line;  // dead: the error line it is sent before a graceful close
  bool linger = false;    // dead: close gracefully (it was dropped, not gone)
};

ControlServer::ControlServer(ServerOptions options)
    : options_(std::move(options)), lingering_(options_.linger, kMaxLingeringConnections) {
  const std::string& path = options_.socket_path;
  const sockaddr_un address = address_or_throw(path);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code error;
    std::filesystem::create_directories(parent, error);
    if (error) throw std::system_error(error, "create " + parent.string());
  }
  remove_stale_socket(path, address);

  listener_ = UniqueFd(socket(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!listener_.valid()) throw_errno(errno, "socket");
  if (bind(listener_.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    throw_errno(errno, "bind " + path);
  }
  struct stat info {};
  if (stat(path.c_str(), &info) == 0) {
    socket_dev_ = info.st_dev;
    socket_ino_ = info.st_ino;
  }
  if (chmod(path.c_str(), 0660) != 0) throw_errno(errno, "chmod " + path);
  // The socket already has the service's own group (Group=hatchlight): no chown, which the
  // unit's system call filter refuses.
  const bool has_group = info.st_ino != 0 && options_.allowed_gid == info.st_gid;
  if (options_.allowed_gid && !has_group &&
      chown(path.c_str(), static_cast<uid_t>(-1), *options_.allowed_gid)) {
    spdlog::warn("control: cannot give {} to group {}: {}", path, *options_.allowed_gid,
                 std::strerror(errno));
  }
  if (listen(listener_.get(), kListenBacklog) != 0) throw_errno(errno, "listen " + path);
  spdlog::info("control: listening on {}", path);
}

ControlServer::~ControlServer() {
  clients_.clear();
  listener_.reset();
  struct stat info {};
  const std::string& path = options_.socket_path;
  if (lstat(path.c_str(), &info) == 0 && info.st_dev == socket_dev_ && info.st_ino == socket_ino_) {
    unlink(path.c_str());
  }
}

std::size_t ControlServer::client_count() const {
  return static_cast<std::size_t>(std::count_if(
      clients_.begin(), clients_.end(), [](const auto& entry) { return !entry.second->dead; }));
}

std::size_t ControlServer::output_bytes() const {
  std::size_t total = 0;
  for (const auto& [id, client] : clients_) total += client->output.held_bytes();
  return total;
}

bool ControlServer::connected(ClientId client) const { return find(client) != nullptr; }

ControlServer::Client* ControlServer::find(ClientId id) const {
  auto it = clients_.find(id);
  return it == clients_.end() || it->second->dead ? nullptr : it->second.get();
}

std::vector<ConnectionSlot> ControlServer::slots() const {
  std::vector<ConnectionSlot> result;
  for (const auto& [id, client] : clients_) {
    if (!client->dead) result.push_back({id, client->privileged, client->last_request_ns});
  }
  return result;
}

std::size_t ControlServer::screenshots_in_flight() const {
  return static_cast<std::size_t>(
      std::count_if(clients_.begin(), clients_.end(), [](const auto& entry) {
        return !entry.second->dead && entry.second->screenshot_seq.has_value();
      }));
}

void ControlServer::append_poll_fds(std::vector<pollfd>& fds) const {
  fds.push_back({listener_.get(), POLLIN, 0});
  for (const auto& [id, client] : clients_) {
    if (client->dead) continue;
    const bool pending = !client->output.empty();
    fds.push_back({client->fd.get(), static_cast<short>(POLLIN | (pending ? POLLOUT : 0)), 0});
  }
  lingering_.append_poll_fds(fds);
}

int ControlServer::poll_timeout_ms(std::uint64_t now_ns) const {
  std::optional<std::uint64_t> wait_ns =
      ns_until_next_idle(slots(), now_ns, to_ns(options_.idle_timeout));
  for (std::optional<std::uint64_t> other_ns :
       {lingering_.ns_until_next_close(now_ns), ns_until_next_stall(now_ns)}) {
    if (other_ns) wait_ns = std::min(wait_ns.value_or(*other_ns), *other_ns);
  }
  if (!wait_ns) return -1;
  // Rounded up, so that the loop does not wake just before the deadline and spin.
  const std::uint64_t ms = (*wait_ns + 999'999) / 1'000'000;
  return static_cast<int>(std::min<std::uint64_t>(ms, std::numeric_limits<int>::max()));
}

void ControlServer::service(const std::vector<pollfd>& fds, RequestHandler& handler) {
  const std::uint64_t now_ns = monotonic_ns();
  bool listener_ready = false;
  for (const pollfd& entry : fds) {
    if (entry.revents == 0) continue;
    if (entry.fd == listener_.get()) {
      listener_ready = true;
      continue;
    }
    auto it = std::find_if(clients_.begin(), clients_.end(),
                           [&](const auto& c) { return c.second->fd.get() == entry.fd; });
    if (it == clients_.end() || it->second->dead) continue;
    Client& client = *it->second;
    if (entry.revents & (POLLIN | POLLHUP | POLLERR)) read_from(client, handler, now_ns);
    if (!client.dead && (entry.revents & POLLOUT)) flush(client);
    if (entry.revents & POLLNVAL) client.dead = true;
  }
  drop_idle_clients(now_ns);
  drop_stalled_clients(now_ns);
  lingering_.service(fds, now_ns);
  sweep(handler);
  // Accept last: a new client may reuse the number of an fd closed above. Clients dropped to
  // make room are swept at once.
  if (listener_ready) {
    accept_clients(now_ns);
    sweep(handler);
  }
}

void ControlServer::accept_clients(std::uint64_t now_ns) {
  for (;;) {
    UniqueFd fd(accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC));
    if (!fd.valid()) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        spdlog::warn("control: accept failed: {}", std::strerror(errno));
      }
      return;
    }
    const PeerCheck peer = check_peer(fd.get(), options_.allowed_gid);
    if (!peer.allowed) {
      spdlog::warn("control: refusing {}", peer.who);
      lingering_.close_after(
          std::move(fd), error_line(0, {"peer", peer.who + " may not use this socket"}), now_ns);
      continue;
    }
    const SlotDecision slot = decide_slot(slots(), options_.max_clients, peer.privileged);
    if (!slot.admit) {
      spdlog::warn("control: refusing {}: {} clients already", peer.who, options_.max_clients);
      const std::string why = "too many clients (" + std::to_string(options_.max_clients) + ")";
      lingering_.close_after(std::move(fd), error_line(0, {"clients", why}), now_ns);
      continue;
    }
    if (slot.drop) {
      if (Client* victim = find(*slot.drop)) {
        drop(*victim, 0, {"clients", "dropped to make room for a privileged client"});
      }
    }
    const ClientId id = next_id_++;
    spdlog::debug("control: client {} connected ({})", id, peer.who);
    clients_.emplace(
        id, std::make_unique<Client>(id, std::move(fd), peer.privileged, options_, now_ns));
  }
}

void ControlServer::read_from(Client& client, RequestHandler& handler, std::uint64_t now_ns) {
  char buffer[16384];
  std::size_t budget = kReadBudget;
  bool closed = false;
  while (budget > 0) {
    const ssize_t n = recv(client.fd.get(), buffer, std::min(sizeof buffer, budget), 0);
    if (n > 0) {
      client.lines.feed({buffer, static_cast<std::size_t>(n)});
      budget -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    closed = true;  // EOF or a hard error
    break;
  }
  // Answer what arrived even when the peer already closed its end.
  while (std::optional<LineReader::Line> line = client.lines.next()) {
    if (!line->too_long) client.last_request_ns = now_ns;
    handle_line(client, line->text, line->too_long, handler);
    if (client.dead) return;
  }
  if (closed) {
    spdlog::debug("control: client {} disconnected", client.id);
    client.dead = true;
  }
}

void ControlServer::handle_line(Client& client, const std::string& line, bool too_long,
                                RequestHandler& handler) {
  if (too_long) {
    queue(client, 0,
          encode_reply(Reply::failure(
              0, {"line", "longer than " + std::to_string(kMaxLineBytes) + " bytes"})));
    return;
  }
  Result<Request, RequestError> request = parse_request(line);
  const std::uint64_t seq = request ? request.value().seq : request.error().seq;
  if (!client.limiter.allow(monotonic_ns())) {
    queue(client, seq, encode_reply(Reply::failure(seq, {"rate", "too many requests, slow down"})));
    return;
  }
  if (!request) {
    queue(client, seq, encode_reply(Reply::failure(seq, request.error().error)));
    return;
  }
  if (request.value().command == Command::Screenshot) {
    if (std::optional<Error> refusal = screenshot_refusal(
            client.screenshot_seq, screenshots_in_flight(), options_.max_screenshots_in_flight)) {
      queue(client, seq, encode_reply(Reply::failure(seq, *refusal)));
      return;
    }
    client.screenshot_seq = seq;
    client.screenshot_answered = false;
  }
  if (std::optional<Reply> reply = handler.handle(client.id, request.value())) {
    if (request.value().command == Command::Screenshot) client.screenshot_seq.reset();  // no png
    send_reply(client.id, *reply);
  }
}

void ControlServer::send_reply(ClientId id, const Reply& reply) {
  Client* client = find(id);
  if (!client) return;
  std::string line = encode_reply(reply);
  if (line.size() + 1 > kMaxLineBytes) {
    spdlog::error("control: reply to {} too long ({} bytes), sending an error", id, line.size());
    line = encode_reply(Reply::failure(reply.seq, {"reply", "reply too long"}));
  }
  queue(*client, reply.seq, line);
}

void ControlServer::send_png(ClientId id, std::uint64_t seq, std::span<const std::uint8_t> png) {
  Client* client = find(id);
  if (!client) return;
  if (client->output.empty()) client->output_progress_ns = monotonic_ns();
  client->output.append_payload(encode_reply(Reply::png_header(seq, png.size())), png);
  if (client->screenshot_seq == seq) client->screenshot_answered = true;
  flush(*client);
}

void ControlServer::queue(Client& client, std::uint64_t seq, std::string_view line) {
  if (client.output.empty()) client.output_progress_ns = monotonic_ns();
  client.output.append_line(line);
  flush(client);
  if (client.dead) return;
  if (client.output.line_bytes() > options_.max_client_output_bytes) {
    drop(client, seq,
         {"clients", "output backlog: over " + std::to_string(options_.max_client_output_bytes) +
                         " bytes of replies unread"});
    return;
  }
  enforce_total_output();
}

void ControlServer::flush(Client& client) {
  bool progressed = false;
  while (!client.output.empty()) {
    const std::string_view pending = client.output.front();
    const ssize_t n =
        send(client.fd.get(), pending.data(), pending.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      client.output.consume(static_cast<std::size_t>(n));
      progressed = true;
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    spdlog::debug("control: client {} write failed: {}", client.id, std::strerror(errno));
    client.dead = true;
    return;
  }
  if (progressed) client.output_progress_ns = monotonic_ns();
  if (client.screenshot_answered && client.output.payload_bytes() == 0) {
    client.screenshot_seq.reset();  // written whole: the next one may come
    client.screenshot_answered = false;
  }
}

void ControlServer::drop(Client& client, std::uint64_t seq, const Error& why) {
  spdlog::warn("control: dropping client {}: {}: {}", client.id, why.field, why.message);
  // A line cannot go into the middle of a half-written reply: then it goes unsaid.
  if (client.output.at_message_boundary()) client.last_line = error_line(seq, why);
  client.output.clear();
  client.dead = true;
  client.linger = true;
}

void ControlServer::drop_idle_clients(std::uint64_t now_ns) {
  const std::chrono::duration<double> timeout = options_.idle_timeout;
  for (ClientId id : idle_clients(slots(), now_ns, to_ns(options_.idle_timeout))) {
    drop(*find(id), 0, {"idle", fmt::format("no request for {:g} s", timeout.count())});
  }
}

void ControlServer::drop_stalled_clients(std::uint64_t now_ns) {
  const std::uint64_t stall_ns = to_ns(options_.write_stall);
  const std::chrono::duration<double> stall = options_.write_stall;
  for (const auto& [id, client] : clients_) {
    if (client->dead || client->output.empty()) continue;
    if (client->output_progress_ns + stall_ns > now_ns) continue;  // progress may be after now_ns
    drop(*client, 0, {"clients", fmt::format("took no reply for {:g} s", stall.count())});
  }
}

std::optional<std::uint64_t> ControlServer::ns_until_next_stall(std::uint64_t now_ns) const {
  const std::uint64_t stall_ns = to_ns(options_.write_stall);
  std::optional<std::uint64_t> soonest;
  for (const auto& [id, client] : clients_) {
    if (client->dead || client->output.empty()) continue;
    const std::uint64_t due_ns = client->output_progress_ns + stall_ns;
    const std::uint64_t wait_ns = due_ns > now_ns ? due_ns - now_ns : 0;
    soonest = std::min(soonest.value_or(wait_ns), wait_ns);
  }
  return soonest;
}

void ControlServer::enforce_total_output() {
  for (;;) {
    std::size_t total = 0;
    Client* largest = nullptr;
    for (const auto& [id, client] : clients_) {
      if (client->dead) continue;
      total += client->output.line_bytes();
      if (!largest || client->output.line_bytes() > largest->output.line_bytes()) {
        largest = client.get();
      }
    }
    if (total <= options_.max_total_output_bytes || !largest) return;
    drop(*largest, 0,
         {"clients", "output backlog: all clients together over " +
                         std::to_string(options_.max_total_output_bytes) +
                         " bytes of replies unread, this one the most"});
  }
}

void ControlServer::sweep(RequestHandler& handler) {
  const std::uint64_t now_ns = monotonic_ns();
  for (auto it = clients_.begin(); it != clients_.end();) {
    if (it->second->dead) {
      const ClientId id = it->first;
      if (it->second->linger) {
        lingering_.close_after(std::move(it->second->fd), it->second->last_line, now_ns);
      }
      it = clients_.erase(it);
      handler.on_disconnect(id);
    } else {
      ++it;
    }
  }
}

}  // namespace hatchlight::control
