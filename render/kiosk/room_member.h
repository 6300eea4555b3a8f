#pragma once
// A kiosk's membership in a room of kiosks ([mqtt] in hatchlight.toml): it subscribes to the
// room's control topic and publishes its own health. It never publishes control. Received
// payloads go through the control contract (parse_control_payload = the socket's
// parse_request) and the ordering rule (control/room/update_order.h); what survives both is
// handed to the kiosk loop to apply like a socket `set`. Lives in the kiosk's poll() loop.
#include <cstdint>
#include <string>
#include <vector>

#include <poll.h>

#include "control/assignment.h"
#include "control/control_state.h"
#include "control/protocol.h"
#include "control/room/mosquitto_link.h"
#include "control/room/mqtt_settings.h"
#include "control/room/update_order.h"

namespace hatchlight::app {

class RoomMember {
 public:
  // Starts connecting; never blocks on the broker. Throws when this build has no libmosquitto.
  explicit RoomMember(const control::room::MqttSettings& settings);

  void append_poll_fds(std::vector<pollfd>& fds) { link_.append_poll_fds(fds); }
  // Until the link's next duty or the next status publish.
  int poll_timeout_ms(std::uint64_t now_ns) const;
  // The sets to apply now, each already validated and ordered: the assignments that survived the
  // ordering rule, and the scene asked for (a name; dropped with a stale or kept-local message).
  std::vector<control::Request> service(const std::vector<pollfd>& fds);
  // A local input (socket `set` with t_ns != 0) changed these keys.
  void local_change(const control::ChangeSet& changes) { order_.local_change(changes.keys()); }

  bool status_due(std::uint64_t now_ns) const { return now_ns >= next_status_ns_; }
  // Publishes `fields` (the kiosk's status) retained on this kiosk's status topic.
  void publish_status(std::vector<control::ReplyField> fields, std::uint64_t now_ns);
  // Clean shutdown: status state=offline, then disconnect.
  void leave();

  // For `ctl status`: "connected", "connecting" or "retrying".
  std::string state() const { return link_.state_name(); }

 private:
  control::room::LinkSettings link_settings(const control::room::MqttSettings& settings) const;

  std::string control_topic_;
  std::string status_topic_;
  std::uint64_t status_interval_ns_;
  control::room::MosquittoLink link_;
  control::room::UpdateOrder order_;
  std::uint64_t next_status_ns_ = 0;
  std::uint64_t rejected_ = 0;  // network payloads refused, reported in the status
};

}  // namespace hatchlight::app
