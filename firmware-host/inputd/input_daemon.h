#pragma once
// The daemon's event loop: plays inputs through the mapping and keeps the renderer in step.
// On every (re)connect it sends the full mapped state first, then one `set` per batch of
// inputs; while the renderer is away it keeps mapping inputs (nothing is lost: the next full
// state carries them) and retries with exponential backoff.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "control/client.h"
#include "mapping/mapping.h"
#include "sim/timeline_player.h"

namespace hatchlight::inputd {

struct DaemonOptions {
  std::string socket_path;
  bool loop = false;  // replay the timeline forever instead of finishing after one pass
  std::chrono::milliseconds reconnect_min{50};
  std::chrono::milliseconds reconnect_max{2000};
  std::chrono::milliseconds loop_pause{1000};  // between passes of a looping timeline
};

class InputDaemon {
 public:
  InputDaemon(mapping::Mapping mapping, std::optional<sim::Timeline> timeline,
              DaemonOptions options);

  // One loop iteration: waits at most `max_wait` for the socket, the next due event or the
  // next reconnect attempt, then handles what is ready.
  void step(std::chrono::milliseconds max_wait);
  // A non-looping timeline has been played and its last message acknowledged.
  bool finished() const;
  // Replies that were errors (the renderer rejected a message).
  std::uint64_t rejected() const { return rejected_; }

 private:
  void try_connect(std::uint64_t now_ns);
  void lost_connection(const std::string& why, std::uint64_t now_ns);
  void send_set(control::Update update, std::uint64_t t_ns);
  void play_due_events(std::uint64_t now_ns);
  void read_replies(short revents, std::uint64_t now_ns);
  // Milliseconds until something is due (event or reconnect), at most `max_wait`.
  int poll_timeout_ms(std::uint64_t now_ns, std::chrono::milliseconds max_wait) const;

  mapping::Mapping mapping_;
  std::optional<sim::TimelinePlayer> player_;
  DaemonOptions options_;
  control::ControlClient client_;

  std::uint64_t timeline_start_ns_;
  std::uint64_t next_seq_ = 1;
  std::uint64_t last_sent_seq_ = 0;   // 0 until something was sent on a connection
  std::uint64_t last_acked_seq_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t next_connect_ns_ = 0;
  std::chrono::milliseconds backoff_;
  bool warned_absent_ = false;  // log the renderer's absence once, not every retry
};

}  // namespace hatchlight::inputd
