#pragma once
// A /dev/input/eventN node: opened non-blocking, timestamps switched to CLOCK_MONOTONIC
// (EVIOCSCLOCKID, so they compare with every other input time) and, when asked, grabbed
// (EVIOCGRAB) so no desktop or console also reacts to the exhibit's knob. Device code: thin.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <linux/input.h>

#include "control/util/unique_fd.h"
#include "evdev/evdev_inputs.h"

namespace hatchlight::evdev {

struct EvdevInfo {
  std::string path;
  std::string name;
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
};

struct EvdevGone {};  // unplugged (or any read error)
using EvdevRead = std::variant<std::vector<EvdevEvent>, EvdevGone>;

// struct input_event (time already CLOCK_MONOTONIC) as plain values.
EvdevEvent to_evdev_event(const input_event& event);

class EvdevNode {
 public:
  // Throws std::runtime_error naming the node and the reason.
  explicit EvdevNode(const std::string& path);

  const EvdevInfo& info() const { return info_; }
  int fd() const { return fd_.get(); }
  // Takes the device for this process alone; throws when another process holds it.
  void grab();
  // Every event pending now (possibly none).
  EvdevRead read();

 private:
  control::UniqueFd fd_;
  EvdevInfo info_;
};

}  // namespace hatchlight::evdev
