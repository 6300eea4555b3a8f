#pragma once
// The renderer's side of the control socket: a Unix stream socket server that lives inside the
// renderer's poll() loop. Non-blocking, no threads. The renderer owns the state; the server
// only parses, rate-limits and routes requests to a RequestHandler and writes the replies.
//
//   ControlServer server({.socket_path = default_socket_path()});
//   for (;;) {
//     fds.clear(); renderer_fds(fds); server.append_poll_fds(fds);
//     poll(fds.data(), fds.size(), timeout);
//     server.service(fds, handler);
//   }
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <poll.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "control/protocol.h"
#include "control/transport/socket_path.h"
#include "control/util/unique_fd.h"

namespace hatchlight::control {

using ClientId = std::uint64_t;  // never reused within one server's life

struct ServerOptions {
  std::string socket_path = default_socket_path();
  // Besides root and the server's own uid, members of this group may connect.
  std::optional<gid_t> allowed_gid = std::nullopt;
  double rate_per_second = 1000.0;  // sustained requests per client
  double rate_burst = 1000.0;
  std::size_t max_clients = 32;
  // A client whose unsent replies exceed this (it stopped reading) is dropped.
  std::size_t max_pending_output = 96u << 20;
};

class RequestHandler {
 public:
  virtual ~RequestHandler() = default;
  // A parsed, valid request. Return the reply, or std::nullopt to defer it: then answer later
  // with ControlServer::send_reply or send_png (e.g. a screenshot after the next frame).
  virtual std::optional<Reply> handle(ClientId client, const Request& request) = 0;
  // The client is gone (disconnected, errored or dropped); forget deferred work for it.
  virtual void on_disconnect(ClientId /*client*/) {}
};

class ControlServer {
 public:
  // Creates the parent directory if missing, replaces a stale socket (one nobody listens on),
  // listens and sets mode 0660. Throws std::system_error when the path is in use or unusable.
  explicit ControlServer(ServerOptions options);
  ~ControlServer();  // closes every connection and removes the socket file
  ControlServer(const ControlServer&) = delete;
  ControlServer& operator=(const ControlServer&) = delete;

  // Appends the listening socket and every client (POLLOUT too while replies are pending).
  void append_poll_fds(std::vector<pollfd>& fds) const;
  // Handles the entries of `fds` that belong to this server (others are ignored): accepts,
  // reads, parses, calls `handler`, writes replies, drops clients that hung up or misbehaved.
  void service(const std::vector<pollfd>& fds, RequestHandler& handler);

  // Deferred answers. Silently ignored when the client is gone.
  void send_reply(ClientId client, const Reply& reply);
  void send_png(ClientId client, std::uint64_t seq, std::span<const std::uint8_t> png);

  bool connected(ClientId client) const;
  std::size_t client_count() const;  // live clients
  const std::string& path() const { return options_.socket_path; }

 private:
  struct Client;

  Client* find(ClientId id) const;
  void accept_clients();
  void read_from(Client& client, RequestHandler& handler);
  void handle_line(Client& client, const std::string& line, bool too_long, RequestHandler& handler);
  void queue(Client& client, std::string_view bytes);
  void flush(Client& client);
  // Removes clients marked dead (hung up, failed I/O, overflowing queue) and tells `handler`.
  // A client that dies in send_reply() stays listed, dead, until the next service().
  void sweep(RequestHandler& handler);

  ServerOptions options_;
  UniqueFd listener_;
  dev_t socket_dev_ = 0;  // identity of our socket file, so we never unlink a successor's
  ino_t socket_ino_ = 0;
  ClientId next_id_ = 1;
  std::map<ClientId, std::unique_ptr<Client>> clients_;
};

}  // namespace hatchlight::control
