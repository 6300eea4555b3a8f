#pragma once
// The daemon's side of a room of kiosks ([mqtt] in inputd.toml): publishes its full mapped
// state to <prefix>/<exhibit>/control (QoS 1, retained), so every kiosk of the exhibit follows
// one control surface and a kiosk that (re)boots comes up in the current state. The full state,
// not the last batch: the retained copy is all a fresh kiosk gets, so it must be complete.
// Each message is stamped with this daemon's origin, a random session per run and a seq that
// grows only when the state changes; after a broker outage the same message (same seq) is
// sent again, which kiosks that already had it drop (control/room/update_order.h).
// Coalesced: at most one state per kMinRoomPublishInterval; a newer state replaces the waiting
// one (it is complete and absolute), and the last one always goes once its turn comes.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <poll.h>

#include "control/assignment.h"
#include "control/room/mosquitto_link.h"
#include "control/room/mqtt_settings.h"
#include "control/transport/rate_limiter.h"

namespace hatchlight::inputd {

// Between two states published to the room: the broker hands each to every kiosk of the
// exhibit, which draws at most one frame per 16 ms at 60 Hz, so 50 states/s keep a turning knob
// smooth there; faster ones would only load the broker and the kiosks, and are merged instead.
inline constexpr std::chrono::milliseconds kMinRoomPublishInterval{20};

class RoomPublisher {
 public:
  // Starts connecting; never blocks on the broker. Throws when this build has no libmosquitto.
  explicit RoomPublisher(const control::room::MqttSettings& settings);

  void append_poll_fds(std::vector<pollfd>& fds) { link_.append_poll_fds(fds); }
  // Also publishes the waiting state once its turn has come.
  void service(const std::vector<pollfd>& fds);
  // The link's deadline, or the waiting state's turn if sooner; -1: nothing due.
  int poll_timeout_ms() const;
  // The daemon's full mapped state; published (now, or when its turn comes) when it differs
  // from the last one.
  void publish_state(const control::Update& state, std::uint64_t t_ns);
  // Nothing waits, and every state published has been acknowledged by the broker.
  bool idle() const { return !waiting_ && link_.idle(); }

 private:
  struct Waiting {
    control::Update state;
    std::uint64_t t_ns;  // its oldest input's
  };
  void publish_if_due(std::uint64_t now_ns);

  std::string topic_;
  std::string origin_;
  std::uint64_t session_;
  std::uint64_t next_seq_ = 1;
  control::Update last_state_;
  bool published_ = false;
  std::optional<Waiting> waiting_;  // the newest state not yet published
  control::RateLimiter pace_;
  control::room::MosquittoLink link_;
};

}  // namespace hatchlight::inputd
