#pragma once
// Show control over OSC in the daemon ([osc] enabled): the UDP port polled in the daemon's
// loop. Each datagram is checked in order of cost: its sender against the allow-list and its
// rate (osc/osc_sender_policy.h), its size, then decoded (osc/osc_datagram.h) and interpreted
// against the vocabulary (osc/osc_commands.h). A set goes into the daemon's mapped state like
// any knob's (last writer wins per key); a get or status is answered to the sender at once. A
// refused message changes nothing: it is logged with sender, address and field, and an allowed
// sender is told on /hatchlight/error ADDRESS FIELD MESSAGE.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <poll.h>

#include "control/assignment.h"
#include "control/util/result.h"
#include "osc/osc_sender_policy.h"
#include "osc/osc_settings.h"
#include "osc/osc_socket.h"

namespace hatchlight::inputd {

// Datagrams read per turn of the daemon's loop: a burst at every allowed sender's rate is a few
// hundred per 200 ms poll; past this the rest wait for the next turn, so a flood of any size
// cannot keep the loop from the renderer and the devices.
inline constexpr std::size_t kMaxOscDatagramsPerTurn = 256;

// What OSC asks of the daemon.
struct OscDaemonHooks {
  // An admitted set: checked, to go into the mapped state (t_ns: when it was read).
  std::function<void(const control::Update& update, std::uint64_t t_ns)> assign;
  // The daemon's mapped value of `key`; nullopt when nothing of this daemon has set it.
  std::function<std::optional<control::Value>(const std::string& key)> value;
  // The daemon's status as NAME=VALUE strings: renderer, devices.
  std::function<std::vector<std::string>()> status;
};

class OscControl {
 public:
  // Errors name the field: osc.bind or osc.port (e.g. the port is taken).
  static control::Result<std::unique_ptr<OscControl>> open(const osc::OscSettings& settings);

  void append_poll_fd(std::vector<pollfd>& fds) const;
  // Handles what the socket holds when `entry` (its pollfd) is readable.
  void service(const pollfd& entry, std::uint64_t now_ns, const OscDaemonHooks& hooks);
  int port() const { return socket_.port(); }
  // Messages refused (from allowed senders within their rate), since start.
  std::uint64_t rejected() const { return rejected_; }

 private:
  OscControl(osc::OscSocket socket, std::vector<std::string> allow)
      : socket_(std::move(socket)), policy_(std::move(allow)) {}
  void handle(const osc::Datagram& datagram, std::uint64_t now_ns, const OscDaemonHooks& hooks);
  // Logs and counts a refused message, and tells its sender.
  void refuse(const osc::Datagram& to, const std::string& address, const control::Error& error);
  // /hatchlight/error ADDRESS FIELD MESSAGE to the sender.
  void send_error(const osc::Datagram& to, const std::string& address, const control::Error& error);

  osc::OscSocket socket_;
  osc::OscSenderPolicy policy_;
  std::uint64_t rejected_ = 0;
};

}  // namespace hatchlight::inputd
