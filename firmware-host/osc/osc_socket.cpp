#include "osc/osc_socket.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <fmt/format.h>

#include "osc/osc_settings.h"

namespace hatchlight::osc {

namespace {

std::string numeric_address(const sockaddr_storage& from) {
  char text[INET6_ADDRSTRLEN] = {};
  if (from.ss_family == AF_INET) {
    const auto* v4 = reinterpret_cast<const sockaddr_in*>(&from);
    return inet_ntop(AF_INET, &v4->sin_addr, text, sizeof text) ? text : "";
  }
  const auto* v6 = reinterpret_cast<const sockaddr_in6*>(&from);
  if (!inet_ntop(AF_INET6, &v6->sin6_addr, text, sizeof text)) return {};
  return canonical_address(text);  // an IPv4 sender on a dual-stack socket reads as IPv4
}

int port_of(const sockaddr_storage& address) {
  return address.ss_family == AF_INET
             ? ntohs(reinterpret_cast<const sockaddr_in*>(&address)->sin_port)
             : ntohs(reinterpret_cast<const sockaddr_in6*>(&address)->sin6_port);
}

}  // namespace

control::Result<OscSocket> OscSocket::open(const std::string& address, int port) {
  sockaddr_storage bound{};
  socklen_t length = 0;
  auto* v4 = reinterpret_cast<sockaddr_in*>(&bound);
  auto* v6 = reinterpret_cast<sockaddr_in6*>(&bound);
  if (inet_pton(AF_INET, address.c_str(), &v4->sin_addr) == 1) {
    v4->sin_family = AF_INET;
    v4->sin_port = htons(static_cast<std::uint16_t>(port));
    length = sizeof *v4;
  } else if (inet_pton(AF_INET6, address.c_str(), &v6->sin6_addr) == 1) {
    v6->sin6_family = AF_INET6;
    v6->sin6_port = htons(static_cast<std::uint16_t>(port));
    length = sizeof *v6;
  } else {
    return control::Error{"bind", "'" + address + "' is not a numeric IPv4 or IPv6 address"};
  }
  control::UniqueFd fd(socket(bound.ss_family, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd.valid()) {
    // The shipped hatchlight-inputd.service allows no IP sockets until a drop-in says so.
    const std::string hint = errno == EAFNOSUPPORT
                                 ? " (under systemd: add AF_INET AF_INET6 to the unit's "
                                   "RestrictAddressFamilies=, see deploy/README.md)"
                                 : "";
    return control::Error{"bind", fmt::format("socket: {}{}", std::strerror(errno), hint)};
  }
  if (bind(fd.get(), reinterpret_cast<const sockaddr*>(&bound), length) != 0) {
    return control::Error{"port", fmt::format("cannot listen on {} port {}: {}", address, port,
                                              std::strerror(errno))};
  }
  socklen_t bound_length = sizeof bound;
  getsockname(fd.get(), reinterpret_cast<sockaddr*>(&bound), &bound_length);
  return OscSocket(std::move(fd), port_of(bound));
}

std::optional<Datagram> OscSocket::receive(std::size_t max_bytes) {
  Datagram datagram;
  datagram.bytes.resize(max_bytes);
  datagram.from_length = sizeof datagram.from;
  // MSG_TRUNC: the return value is the datagram's whole length, so an oversized one is told.
  const ssize_t length =
      recvfrom(fd_.get(), datagram.bytes.data(), datagram.bytes.size(), MSG_TRUNC,
               reinterpret_cast<sockaddr*>(&datagram.from), &datagram.from_length);
  if (length < 0) return std::nullopt;  // EAGAIN: none waits (any other error: none readable)
  datagram.length = static_cast<std::size_t>(length);
  datagram.bytes.resize(std::min(datagram.length, max_bytes));
  datagram.sender_address = numeric_address(datagram.from);
  const int sender_port = port_of(datagram.from);
  datagram.sender =
      datagram.from.ss_family == AF_INET6 && datagram.sender_address.find(':') != std::string::npos
          ? fmt::format("[{}]:{}", datagram.sender_address, sender_port)
          : fmt::format("{}:{}", datagram.sender_address, sender_port);
  return datagram;
}

void OscSocket::send_to(const Datagram& to, const std::vector<std::uint8_t>& bytes) {
  sendto(fd_.get(), bytes.data(), bytes.size(), MSG_DONTWAIT,
         reinterpret_cast<const sockaddr*>(&to.from), to.from_length);
}

}  // namespace hatchlight::osc
