#pragma once
// What the renderer has yet to hear on one connection, merged per key: the keys changed since
// the last `set`, and the keys of sets sent but not yet answered, so that a set the renderer
// refused for its rate limit goes again inside the next one instead of being lost. Values are
// not kept here: a set takes each key's current value from the mapping's state when it goes,
// so merging any number of changes loses nothing (messages are absolute). Pure: no I/O.
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "control/assignment.h"

namespace hatchlight::inputd {

class UpdateCoalescer {
 public:
  struct Set {
    control::Update assignments;
    std::uint64_t t_ns = 0;  // the oldest input among them; 0: none (e.g. the full state)
  };

  // `update`'s keys changed because of an input seen at `t_ns` (0: no input caused it).
  void changed(const control::Update& update, std::uint64_t t_ns);
  bool pending() const { return !keys_.empty(); }
  // The set to send as `seq`: `state`'s current values of the pending keys, in `state`'s order.
  // Nothing is pending afterwards; the keys are remembered under `seq` until it is answered.
  Set take(const control::Update& state, std::uint64_t seq);
  // The renderer answered `seq` (any request's: replies come in order, so older sets are done
  // too). `resend`: it refused `seq` for its rate, so that set's keys are pending again, with
  // their values at the next take().
  void answered(std::uint64_t seq, bool resend);
  // The connection is gone: nothing pending or awaited (a new one starts from the full state).
  void clear();

 private:
  struct Sent {
    std::uint64_t seq;
    std::vector<std::string> keys;
    std::uint64_t t_ns;
  };

  std::vector<std::string> keys_;  // pending, each once; at most every key the mapping drives
  std::uint64_t t_ns_ = 0;
  std::deque<Sent> sent_;  // unanswered, oldest first; at most the daemon's requests in flight
};

}  // namespace hatchlight::inputd
