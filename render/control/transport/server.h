#pragma once
// The renderer's side of the control socket: a Unix stream socket server that lives inside the
// renderer's poll() loop. Non-blocking, no threads. The renderer owns the state; the server
// only parses, rate-limits and routes requests to a RequestHandler and writes the replies,
// within the caps of server_limits.h (memory, slots, idle time).
//
//   ControlServer server({.socket_path = default_socket_path()});
//   for (;;) {
//     fds.clear(); renderer_fds(fds); server.append_poll_fds(fds);
//     poll(fds.data(), fds.size(), sooner_of(timeout, server.poll_timeout_ms(monotonic_ns())));
//     server.service(fds, handler);
//   }
#include <chrono>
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
#include "control/transport/admission.h"
#include "control/transport/lingering_closes.h"
#include "control/transport/server_limits.h"
#include "control/transport/socket_path.h"
#include "control/util/unique_fd.h"

namespace hatchlight::control {

struct ServerOptions {
  std::string socket_path = default_socket_path();
  // Besides root and the server's own uid, members of this group may connect.
  std::optional<gid_t> allowed_gid = std::nullopt;
  double rate_per_second = 1000.0;  // sustained requests per client
  double rate_burst = 1000.0;
  // The caps of server_limits.h (tests make them small).
  std::size_t max_clients = kMaxClients;
  std::size_t max_client_output_bytes = kMaxClientOutputBytes;
  std::size_t max_total_output_bytes = kMaxTotalOutputBytes;
  std::size_t max_screenshots_in_flight = kMaxScreenshotsInFlight;
  std::chrono::milliseconds idle_timeout = kDefaultIdleTimeout;
  std::chrono::milliseconds linger = kLingerTime;
  std::chrono::milliseconds write_stall = kMaxWriteStall;
};

class RequestHandler {
 public:
  virtual ~RequestHandler() = default;
  // A parsed, valid request. Return the reply, or std::nullopt to defer it: then answer later
  // with ControlServer::send_reply or send_png (e.g. a screenshot after the next frame). A
  // deferred screenshot is answered with send_png: until its payload is written whole, it is
  // the connection's one screenshot in flight.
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
  // How soon service() has work that no descriptor announces (an idle timeout, the end of a
  // lingering close), in ms for poll(); -1: none.
  int poll_timeout_ms(std::uint64_t now_ns) const;
  // Handles the entries of `fds` that belong to this server (others are ignored): accepts,
  // reads, parses, calls `handler`, writes replies, drops clients that hung up, misbehaved or
  // idled out. Call it after every poll(), also one that timed out.
  void service(const std::vector<pollfd>& fds, RequestHandler& handler);
  // Applies from now on, to the clients already connected too.
  void set_idle_timeout(std::chrono::milliseconds timeout) { options_.idle_timeout = timeout; }

  // Deferred answers. Silently ignored when the client is gone.
  void send_reply(ClientId client, const Reply& reply);
  void send_png(ClientId client, std::uint64_t seq, std::span<const std::uint8_t> png);

  bool connected(ClientId client) const;
  std::size_t client_count() const;  // live clients
  std::size_t output_bytes() const;  // memory held for unsent replies, all clients together
  const std::string& path() const { return options_.socket_path; }

 private:
  struct Client;

  Client* find(ClientId id) const;
  std::vector<ConnectionSlot> slots() const;  // of the live clients
  std::size_t screenshots_in_flight() const;
  void accept_clients(std::uint64_t now_ns);
  void read_from(Client& client, RequestHandler& handler, std::uint64_t now_ns);
  void handle_line(Client& client, const std::string& line, bool too_long, RequestHandler& handler);
  // Queues a reply line (for the request `seq`) and enforces the output caps.
  void queue(Client& client, std::uint64_t seq, std::string_view line);
  void flush(Client& client);
  // Marks `client` dead; it is told `error <seq> FIELD MESSAGE` (when no reply is half
  // written) and closed gracefully by sweep().
  void drop(Client& client, std::uint64_t seq, const Error& why);
  void drop_idle_clients(std::uint64_t now_ns);
  // Drops the clients whose waiting replies took no byte for options.write_stall.
  void drop_stalled_clients(std::uint64_t now_ns);
  std::optional<std::uint64_t> ns_until_next_stall(std::uint64_t now_ns) const;
  // Over kMaxTotalOutputBytes: drops the clients with the largest backlogs until under it.
  void enforce_total_output();
  // Removes clients marked dead (hung up, failed I/O, dropped) and tells `handler`. A client
  // that dies in send_reply() stays listed, dead, until the next service().
  void sweep(RequestHandler& handler);

  ServerOptions options_;
  UniqueFd listener_;
  LingeringCloses lingering_;
  dev_t socket_dev_ = 0;  // identity of our socket file, so we never unlink a successor's
  ino_t socket_ino_ = 0;
  ClientId next_id_ = 1;
  std::map<ClientId, std::unique_ptr<Client>> clients_;
};

}  // namespace hatchlight::control
