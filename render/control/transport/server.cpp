#include "control/transport/server.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include <grp.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <spdlog/spdlog.h>

#include "control/transport/line_reader.h"
#include "control/util/monotonic_clock.h"
#include "control/transport/peer_policy.h"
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

bool peer_permitted(int fd, std::optional<gid_t> allowed_gid, std::string& who) {
  ucred credentials{};
  socklen_t length = sizeof credentials;
  if (getsockopt(fd, SOL_SOCKET, SO_PEERCRED, &credentials, &length) != 0) {
    who = "unknown peer";
    return false;
  }
  who = "uid " + std::to_string(credentials.uid) + " pid " + std::to_string(credentials.pid);
  PeerIdentity peer{credentials.uid, credentials.gid, {}};
  if (peer_allowed(peer, geteuid(), allowed_gid)) return true;
  if (!allowed_gid) return false;
  const std::vector<gid_t> groups = supplementary_groups(credentials.uid, credentials.gid);
  peer.groups = groups;
  return peer_allowed(peer, geteuid(), allowed_gid);
}

// Best effort: a refused connection learns why before it is closed.
void refuse(UniqueFd fd, const Error& error) {
  const std::string line = encode_reply(Reply::failure(0, error)) + "\n";
  [[maybe_unused]] ssize_t ignored = send(fd.get(), line.data(), line.size(), MSG_NOSIGNAL);
}

}  // namespace

struct ControlServer::Client {
  Client(ClientId id, UniqueFd fd, const ServerOptions& options)
      : id(id),
        fd(std::move(fd)),
        limiter(options.rate_per_second, options.rate_burst, monotonic_ns()) {}

  ClientId id;
  UniqueFd fd;
  LineReader lines{kMaxLineBytes};
  std::string output;           // replies not yet written
  std::size_t output_sent = 0;  // prefix of `output` already written
  RateLimiter limiter;
  bool dead = false;
};

ControlServer::ControlServer(ServerOptions options) : options_(std::move(options)) {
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

bool ControlServer::connected(ClientId client) const { return find(client) != nullptr; }

ControlServer::Client* ControlServer::find(ClientId id) const {
  auto it = clients_.find(id);
  return it == clients_.end() || it->second->dead ? nullptr : it->second.get();
}

void ControlServer::append_poll_fds(std::vector<pollfd>& fds) const {
  fds.push_back({listener_.get(), POLLIN, 0});
  for (const auto& [id, client] : clients_) {
    if (client->dead) continue;
    const bool pending = client->output_sent < client->output.size();
    fds.push_back({client->fd.get(), static_cast<short>(POLLIN | (pending ? POLLOUT : 0)), 0});
  }
}

void ControlServer::service(const std::vector<pollfd>& fds, RequestHandler& handler) {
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
    if (entry.revents & (POLLIN | POLLHUP | POLLERR)) read_from(client, handler);
    if (!client.dead && (entry.revents & POLLOUT)) flush(client);
    if (entry.revents & POLLNVAL) client.dead = true;
  }
  sweep(handler);
  // Accept last: a new client may reuse the number of an fd closed above.
  if (listener_ready) accept_clients();
}

void ControlServer::accept_clients() {
  for (;;) {
    UniqueFd fd(accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC));
    if (!fd.valid()) {
      if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) {
        spdlog::warn("control: accept failed: {}", std::strerror(errno));
      }
      return;
    }
    std::string who;
    if (!peer_permitted(fd.get(), options_.allowed_gid, who)) {
      spdlog::warn("control: refusing {}", who);
      refuse(std::move(fd), {"peer", who + " may not use this socket"});
      continue;
    }
    if (client_count() >= options_.max_clients) {
      spdlog::warn("control: refusing {}: {} clients already", who, options_.max_clients);
      refuse(std::move(fd), {"clients", "too many clients"});
      continue;
    }
    const ClientId id = next_id_++;
    spdlog::debug("control: client {} connected ({})", id, who);
    clients_.emplace(id, std::make_unique<Client>(id, std::move(fd), options_));
  }
}

void ControlServer::read_from(Client& client, RequestHandler& handler) {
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
    queue(client, encode_reply(Reply::failure(
                      0, {"line", "longer than " + std::to_string(kMaxLineBytes) + " bytes"})));
    return;
  }
  Result<Request, RequestError> request = parse_request(line);
  const std::uint64_t seq = request ? request.value().seq : request.error().seq;
  if (!client.limiter.allow(monotonic_ns())) {
    queue(client, encode_reply(Reply::failure(seq, {"rate", "too many requests, slow down"})));
    return;
  }
  if (!request) {
    queue(client, encode_reply(Reply::failure(seq, request.error().error)));
    return;
  }
  if (std::optional<Reply> reply = handler.handle(client.id, request.value())) {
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
  queue(*client, line);
}

void ControlServer::send_png(ClientId id, std::uint64_t seq, std::span<const std::uint8_t> png) {
  Client* client = find(id);
  if (!client) return;
  client->output.append(encode_reply(Reply::png_header(seq, png.size())) + "\n");
  client->output.append(reinterpret_cast<const char*>(png.data()), png.size());
  flush(*client);
}

void ControlServer::queue(Client& client, std::string_view line) {
  client.output.append(line);
  client.output.push_back('\n');
  flush(client);
}

void ControlServer::flush(Client& client) {
  while (client.output_sent < client.output.size()) {
    const ssize_t n = send(client.fd.get(), client.output.data() + client.output_sent,
                           client.output.size() - client.output_sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n > 0) {
      client.output_sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) break;
    spdlog::debug("control: client {} write failed: {}", client.id, std::strerror(errno));
    client.dead = true;
    return;
  }
  if (client.output_sent == client.output.size()) {
    client.output.clear();
    client.output_sent = 0;
  } else if (client.output.size() - client.output_sent > options_.max_pending_output) {
    spdlog::warn("control: client {} is not reading its replies, dropping it", client.id);
    client.dead = true;
  }
}

void ControlServer::sweep(RequestHandler& handler) {
  for (auto it = clients_.begin(); it != clients_.end();) {
    if (it->second->dead) {
      const ClientId id = it->first;
      it = clients_.erase(it);
      handler.on_disconnect(id);
    } else {
      ++it;
    }
  }
}

}  // namespace hatchlight::control
