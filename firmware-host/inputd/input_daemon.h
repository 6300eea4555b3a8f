#pragma once
// The daemon's event loop: one poll() over the control socket and every live device fd; feeds
// device and timeline inputs through the long-press detector and the mapping and keeps the
// renderer in step. Decoder deadlines (reorder window, debounce, long press) bound the wait.
// On every (re)connect it sends the full mapped state first, then one `set` per batch of
// inputs, and a `devices` report whenever a device comes or goes; while the renderer is away it
// keeps mapping inputs (nothing is lost: the next full state carries them) and retries with
// exponential backoff.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/transport/client.h"
#include "inputd/live_inputs.h"
#include "inputd/long_press_detector.h"
#include "inputd/room_publisher.h"
#include "mapping/mapping.h"
#include "sim/timeline_player.h"

namespace hatchlight::inputd {

struct DaemonOptions {
  std::string socket_path;
  bool loop = false;  // replay the timeline forever instead of finishing after one pass
  std::chrono::milliseconds reconnect_min{50};
  std::chrono::milliseconds reconnect_max{2000};
  std::chrono::milliseconds loop_pause{1000};  // between passes of a looping timeline
  std::chrono::milliseconds long_press{800};   // a button held this long also sends LongPress
  bool local_socket = true;  // false: no renderer on this machine (a room's control surface)
  control::room::MqttSettings room = {};  // [mqtt]: enabled, also publish to the room's broker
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
  // Replies that were errors (the renderer rejected a message).
  std::uint64_t rejected() const { return rejected_; }

 private:
  void try_connect(std::uint64_t now_ns);
  void lost_connection(const std::string& why, std::uint64_t now_ns);
  void send_set(control::Update update, std::uint64_t t_ns);
  void send(control::Request request);
  // Sends the device list when it differs from what this connection last heard.
  void report_devices();
  std::vector<control::DevicePresence> devices() const;
  std::vector<mapping::TimedInput> due_timeline_inputs(std::uint64_t now_ns);
  // Maps `inputs` (and the long presses due by now) and sends them as one batch.
  void deliver(std::vector<mapping::TimedInput> inputs, std::uint64_t now_ns);
  void read_replies(short revents, std::uint64_t now_ns);
  // Milliseconds until something is due (event, deadline or reconnect), at most `max_wait`.
  int poll_timeout_ms(std::uint64_t now_ns, std::chrono::milliseconds max_wait) const;

  mapping::Mapping mapping_;
  std::optional<sim::TimelinePlayer> player_;
  DaemonOptions options_;
  control::ControlClient client_;
  std::unique_ptr<LiveInputs> live_;
  LongPressDetector long_press_;

  std::uint64_t timeline_start_ns_;
  std::uint64_t next_seq_ = 1;
  std::uint64_t last_sent_seq_ = 0;  // 0 until something was sent on a connection
  std::uint64_t last_acked_seq_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t next_connect_ns_ = 0;
  std::chrono::milliseconds backoff_;
  bool warned_absent_ = false;  // log the renderer's absence once, not every retry
  std::optional<std::vector<control::DevicePresence>> reported_devices_;  // on this connection
  std::unique_ptr<RoomPublisher> room_;                                   // [mqtt] enabled
};

}  // namespace hatchlight::inputd
