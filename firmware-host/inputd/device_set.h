#pragma once
// The configured devices, live: enumerated at start (HID controllers with hidapi's
// hid_enumerate), reopened when they come back (libudev monitor where built with it, else a
// rescan every few seconds while one is missing), dropped on a read error (an unplug). Absence
// is logged once per device, not every rescan, as a warning; why each candidate node was
// refused (permission, busy, other usages) or that none is present follows at info, again
// once until the reason changes. Losing a device loses no control state: the
// mapping holds the absolute values.
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hid/hid_device_entry.h"
#include "hotplug/presence_reporter.h"
#include "inputd/device_config.h"
#include "inputd/event_source.h"
#include "inputd/live_inputs.h"

namespace hatchlight::hotplug {
class UdevMonitor;
}

namespace hatchlight::inputd {

class DeviceSet : public LiveInputs {
 public:
  DeviceSet(DeviceConfig config, std::int64_t now_ns);
  ~DeviceSet() override;

  void append_poll_fds(std::vector<pollfd>& fds) const override;
  std::vector<mapping::TimedInput> service(std::span<const pollfd> ready,
                                           std::int64_t now_ns) override;
  std::optional<std::int64_t> next_deadline_ns() const override;
  std::vector<control::DevicePresence> devices() const override;

 private:
  // Why a device is not open: one line per node refused, or that no node is there.
  using Reasons = std::vector<std::string>;
  struct Slot {
    std::string label;  // "hid.dial", for logs
    std::unique_ptr<EventSource> source;
    Reasons explained = {};  // the reasons last logged for its absence
  };
  void rescan(std::int64_t now_ns);
  std::unique_ptr<EventSource> open_gpio(const GpioKnobDevice& device, Reasons& why) const;
  // `enumerated`: what hidapi lists now, shared by every [hid.*] device of one rescan.
  std::unique_ptr<EventSource> open_hid(const HidControllerDevice& device,
                                        std::span<const hid::HidDeviceEntry> enumerated,
                                        Reasons& why) const;
  std::unique_ptr<EventSource> open_evdev(const EvdevInputDevice& device, Reasons& why) const;
  bool node_in_use(const std::string& node) const;

  DeviceConfig config_;
  std::vector<Slot> slots_;  // gpio, then hid, then evdev tables, in file order
  hotplug::PresenceReporter presence_;
  std::unique_ptr<hotplug::UdevMonitor> monitor_;  // null without libudev
  std::int64_t next_rescan_ns_ = 0;                // without a monitor, while a device is missing
};

}  // namespace hatchlight::inputd
