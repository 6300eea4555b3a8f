#pragma once
// The daemon's OSC port: one non-blocking UDP socket bound to [osc] bind:port, whose fd the
// daemon polls with everything else. Hands out whole datagrams with their sender and sends
// replies back to a sender. Backend: sockets only, no OSC.
#include <sys/socket.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/util/result.h"
#include "control/util/unique_fd.h"

namespace hatchlight::osc {

struct Datagram {
  sockaddr_storage from = {};
  socklen_t from_length = 0;
  std::string sender_address;       // numeric, as OscSettings::allow holds them
  std::string sender;               // "127.0.0.1:57120", "[::1]:57120": for messages
  std::vector<std::uint8_t> bytes;  // at most receive()'s max_bytes of it
  std::size_t length = 0;           // the whole datagram's: more than bytes.size() when cut
};

class OscSocket {
 public:
  // Binds `address` (numeric IPv4 or IPv6) and `port` (0: any free one, for tests). Errors name
  // the field: "bind" or "port".
  static control::Result<OscSocket> open(const std::string& address, int port);

  int fd() const { return fd_.get(); }
  int port() const { return port_; }
  // The next waiting datagram, read into at most `max_bytes`; nullopt when none waits.
  std::optional<Datagram> receive(std::size_t max_bytes);
  // Best effort, like any UDP reply: a full socket buffer drops it.
  void send_to(const Datagram& to, const std::vector<std::uint8_t>& bytes);

 private:
  OscSocket(control::UniqueFd fd, int port) : fd_(std::move(fd)), port_(port) {}
  control::UniqueFd fd_;
  int port_;
};

}  // namespace hatchlight::osc
