#pragma once
// The daemon's side of a room of kiosks ([mqtt] in inputd.toml): publishes its full mapped
// state to <prefix>/<exhibit>/control (QoS 1, retained), so every kiosk of the exhibit follows
// one control surface and a kiosk that (re)boots comes up in the current state. The full state,
// not the last batch: the retained copy is all a fresh kiosk gets, so it must be complete.
// Each message is stamped with this daemon's origin, a random session per run and a seq that
// grows only when the state changes; after a broker outage the same message (same seq) is
// sent again, which kiosks that already had it drop (control/room/update_order.h).
#include <cstdint>
#include <string>
#include <vector>

#include <poll.h>

#include "control/assignment.h"
#include "control/room/mosquitto_link.h"
#include "control/room/mqtt_settings.h"

namespace hatchlight::inputd {

class RoomPublisher {
 public:
  // Starts connecting; never blocks on the broker. Throws when this build has no libmosquitto.
  explicit RoomPublisher(const control::room::MqttSettings& settings);

  void append_poll_fds(std::vector<pollfd>& fds) { link_.append_poll_fds(fds); }
  void service(const std::vector<pollfd>& fds);
  int poll_timeout_ms() const { return link_.poll_timeout_ms(); }
  // The daemon's full mapped state; published when it differs from the last one.
  void publish_state(const control::Update& state, std::uint64_t t_ns);
  // Every state published has been acknowledged by the broker.
  bool idle() const { return link_.idle(); }

 private:
  std::string topic_;
  std::string origin_;
  std::uint64_t session_;
  std::uint64_t next_seq_ = 1;
  control::Update last_state_;
  bool published_ = false;
  control::room::MosquittoLink link_;
};

}  // namespace hatchlight::inputd
