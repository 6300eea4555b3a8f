#pragma once
// What the daemon's poll() loop needs from live devices: their fds, what they produced when
// ready, and when their decoders next need the clock (reorder window, debounce).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include <poll.h>

#include "control/protocol.h"
#include "mapping/input_event.h"

namespace hatchlight::inputd {

class LiveInputs {
 public:
  virtual ~LiveInputs() = default;
  // Appends the fds to wait on (POLLIN).
  virtual void append_poll_fds(std::vector<pollfd>& fds) const = 0;
  // After poll(): `ready` holds the entries this object appended, in order, with revents.
  // Returns the inputs read or due by now_ns, in time order per device.
  virtual std::vector<mapping::TimedInput> service(std::span<const pollfd> ready,
                                                   std::int64_t now_ns) = 0;
  // When service() must run even if no fd is ready.
  virtual std::optional<std::int64_t> next_deadline_ns() const = 0;
  // Every configured device and whether it is open now, in configuration order.
  virtual std::vector<control::DevicePresence> devices() const = 0;
  // The renderer's display is off (closed hours) or on again. A device whose reading costs
  // (the camera) rests meanwhile; the others keep being read, and the daemon drops what they
  // give.
  virtual void set_quiet(bool /*quiet*/, std::int64_t /*now_ns*/) {}
};

}  // namespace hatchlight::inputd
