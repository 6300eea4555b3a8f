#pragma once
// The daemon's event loop: one poll() over the control socket and every live device fd; feeds
// device and timeline inputs through the long-press detector and the mapping and keeps the
// renderer in step. Decoder deadlines (reorder window, debounce, long press) bound the wait.
// On every (re)connect it sends the full mapped state first, then the changed keys, coalesced:
// at most one `set` per kMinRequestInterval, carrying each changed key's latest absolute value,
// so a burst of any speed ends in its final state once the rate allows (a `set` the renderer
// refuses for its rate goes again inside the next one); and a `devices` report whenever a
// device comes or goes, or nothing else was sent for kHeartbeatInterval. While the renderer is
// away it keeps mapping inputs (nothing is lost: the next full state carries them) and retries
// with exponential backoff; a renderer that refuses the connection (`error 0 …`, then closed)
// is retried with a longer one, its reason logged once. With [osc] enabled it also serves show
// control on a UDP port (inputd/osc_control.h): OSC sets go into the same mapped state and the
// same coalesced sets as the devices', so the last writer wins per key. While the renderer's
// display is off (its reply to `devices` says `power=off`, and so does its notice `ok 0 power=…`
// at each change) the daemon is quiet: the timeline waits where it is, the camera is closed, and
// what knobs and buttons give is dropped (a visitor turning a knob in closed hours changes
// nothing).
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/transport/client.h"
#include "control/transport/rate_limiter.h"
#include "inputd/live_inputs.h"
#include "inputd/long_press_detector.h"
#include "inputd/room_publisher.h"
#include "inputd/update_coalescer.h"
#include "mapping/mapping.h"
#include "osc/osc_settings.h"
#include "sim/timeline_player.h"
#ifdef HATCHLIGHT_HAVE_LIBLO
#include "inputd/osc_control.h"
#endif

namespace hatchlight::inputd {

// Between two rounds of requests (a `set` and, when due, a `devices` report): 4 ms is at most
// 500 requests/s, half the renderer's 1000/s per client (control::ServerOptions), so no burst
// meets its limit; changes in between merge into the next set. More gains nothing: the renderer
// draws one frame per 16 ms at 60 Hz, and a single change after a pause still goes at once.
inline constexpr std::chrono::milliseconds kMinRequestInterval{4};
// Requests sent and not yet answered. The renderer answers within a frame; past this many the
// daemon stops sending and merges changes until replies come, so its unsent bytes stay under
// 8 lines of at most control::kMaxLineBytes (32 KiB) however long the renderer is busy.
inline constexpr std::size_t kMaxRequestsInFlight = 8;
// Nothing sent on a connection for this long: the devices report goes again, so the renderer,
// which drops clients silent for 15 s or more, keeps an idle daemon.
inline constexpr std::chrono::seconds kHeartbeatInterval{10};
// A renderer that refuses the connection (all client slots taken, peer not allowed) is retried
// after 0.5 s, doubling up to 30 s: soon enough once a slot frees, and never a spin of
// connections (each costs the renderer an accept and a log line).
inline constexpr std::chrono::milliseconds kRefusalBackoffMin{500};
inline constexpr std::chrono::milliseconds kRefusalBackoffMax{30'000};

struct DaemonOptions {
  std::string socket_path;
  bool loop = false;  // replay the timeline forever instead of finishing after one pass
  std::chrono::milliseconds reconnect_min{50};
  std::chrono::milliseconds reconnect_max{2000};
  std::chrono::milliseconds loop_pause{1000};  // between passes of a looping timeline
  std::chrono::milliseconds long_press{800};   // a button held this long also sends LongPress
  std::chrono::milliseconds request_interval = kMinRequestInterval;
  std::chrono::milliseconds heartbeat = kHeartbeatInterval;
  std::chrono::milliseconds refusal_backoff_min = kRefusalBackoffMin;
  std::chrono::milliseconds refusal_backoff_max = kRefusalBackoffMax;
  bool local_socket = true;  // false: no renderer on this machine (a room's control surface)
  control::room::MqttSettings room = {};  // [mqtt]: enabled, also publish to the room's broker
  osc::OscSettings osc = {};              // [osc]: enabled, serve show control over OSC
};

class InputDaemon {
 public:
  // `live` (may be null) are the devices; a timeline, when given, is played beside them.
  InputDaemon(mapping::Mapping mapping, std::optional<sim::Timeline> timeline,
              DaemonOptions options, std::unique_ptr<LiveInputs> live = nullptr);

  // One loop iteration: waits at most `max_wait` for the socket, a device, the next due event,
  // decoder deadline or reconnect attempt, then handles what is ready.
  void step(std::chrono::milliseconds max_wait);
  // A non-looping timeline has been played and its last message acknowledged.
  bool finished() const;
  // Every driven key with its current value (what a reload carries over to the new mapping).
  control::Update full_state() const { return mapping_.full_state(); }
  // Replies that were errors (the renderer rejected a message), rate refusals aside.
  std::uint64_t rejected() const { return rejected_; }
  // Requests the renderer refused for its rate; their keys went again in a later set.
  std::uint64_t rate_limited() const { return rate_limited_; }
  // Connections the renderer refused or closed before answering anything.
  std::uint64_t refusals() const { return refusals_; }
#ifdef HATCHLIGHT_HAVE_LIBLO
  // The OSC port ([osc] port, or the one the system chose for port 0); 0 without [osc].
  int osc_port() const { return osc_ ? osc_->port() : 0; }
#endif

 private:
  void try_connect(std::uint64_t now_ns);
  void lost_connection(const std::string& why, std::uint64_t now_ns);
  // Backs off after a connection the renderer refused or closed before answering.
  void refused(const std::string& why, std::uint64_t now_ns);
  // Sends what is due, if the pace and the in-flight cap allow: the pending keys' values as one
  // `set`, and the device list when it differs from what this connection last heard or the
  // heartbeat is due.
  void send_due(std::uint64_t now_ns);
  bool may_send(std::uint64_t now_ns) const;
  // The device list differs from what this connection last heard, or the heartbeat is due.
  bool devices_due(const std::vector<control::DevicePresence>& present, std::uint64_t now_ns) const;
  // Assigns the request's seq; false when the connection failed (and is now closed).
  bool send(control::Request request, std::uint64_t now_ns);
  std::vector<control::DevicePresence> devices() const;
  std::vector<mapping::TimedInput> due_timeline_inputs(std::uint64_t now_ns);
  // Maps `inputs` (and the long presses due by now); their keys become pending.
  void deliver(std::vector<mapping::TimedInput> inputs, std::uint64_t now_ns);
  void read_replies(short revents, std::uint64_t now_ns);
  // Absolute values from show control: into the mapped state; the changed keys become pending.
  void assign(const control::Update& update, std::uint64_t t_ns);
  // What /hatchlight/status answers: renderer=connected|absent, osc_rejected=N (messages
  // refused), then NAME=present|absent for each device.
  std::vector<std::string> status_fields() const;
  // A reply's `power=on|off`, if it has one: quiet while off.
  void follow_renderer_power(const std::vector<control::ReplyField>& fields, std::uint64_t now_ns);
  // Milliseconds until something is due (event, deadline, request or reconnect), at most
  // `max_wait`.
  int poll_timeout_ms(std::uint64_t now_ns, std::chrono::milliseconds max_wait) const;

  mapping::Mapping mapping_;
  std::optional<sim::TimelinePlayer> player_;
  DaemonOptions options_;
  control::ControlClient client_;
  std::unique_ptr<LiveInputs> live_;
  LongPressDetector long_press_;

  std::uint64_t timeline_start_ns_;
  std::uint64_t next_seq_ = 1;
  std::uint64_t rejected_ = 0;
  std::uint64_t rate_limited_ = 0;
  std::uint64_t refusals_ = 0;
  std::uint64_t next_connect_ns_ = 0;
  std::chrono::milliseconds backoff_;
  std::chrono::milliseconds refusal_backoff_;
  bool warned_absent_ = false;  // log the renderer's absence once, not every retry
  std::string last_refusal_;    // logged at warning once, until the reason changes
  bool quiet_ = false;          // the renderer's display is off
  std::uint64_t quiet_since_ns_ = 0;

  // What one connection knows: started afresh by every connect.
  struct Connection {
    explicit Connection(control::RateLimiter pace) : pace(pace) {}
    UpdateCoalescer pending;
    control::RateLimiter pace;
    std::uint64_t last_sent_seq = 0;  // 0 until something was sent
    std::uint64_t last_acked_seq = 0;
    std::size_t in_flight = 0;  // requests not yet answered
    std::uint64_t last_request_ns = 0;
    bool answered = false;                  // the renderer replied: it took the connection
    std::optional<control::Error> refusal;  // its `error 0 …` line, if it sent one
    std::uint64_t devices_seq = 0;          // the last devices report's
    // The renderer refused a report with absence reasons (it is older than them): reports
    // go without.
    bool devices_without_reasons = false;
    std::optional<std::vector<control::DevicePresence>> reported_devices;
  };
  Connection link_;
  std::unique_ptr<RoomPublisher> room_;  // [mqtt] enabled
#ifdef HATCHLIGHT_HAVE_LIBLO
  std::unique_ptr<OscControl> osc_;  // [osc] enabled
#endif
};

}  // namespace hatchlight::inputd
