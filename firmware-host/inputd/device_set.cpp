#include "inputd/device_set.h"

#include <algorithm>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "hid/report_descriptor.h"
#include "hid/sysfs_report_descriptor.h"
#include "hotplug/device_nodes.h"
#include "inputd/evdev_source.h"
#include "inputd/hid_matching.h"
#include "inputd/hid_source.h"
#ifdef HATCHLIGHT_HAVE_HIDAPI
#include "hid/hidapi_backend.h"
#endif
#ifdef HATCHLIGHT_HAVE_GPIOD
#include "inputd/gpio_knob_source.h"
#endif
#ifdef HATCHLIGHT_HAVE_UDEV
#include "hotplug/udev_monitor.h"
#endif

namespace hatchlight::inputd {

namespace {
// Without a udev monitor, how often to look again for a missing device.
constexpr std::int64_t kRescanIntervalNs = 2'000'000'000;

std::vector<hid::HidDeviceEntry> enumerate_hid() {
#ifdef HATCHLIGHT_HAVE_HIDAPI
  try {
    std::vector<hid::HidDeviceEntry> listed = hid::enumerate_hid_devices();
    // What hidapi sees, for a technician matching a [hid.*] table to a controller.
    spdlog::debug("inputd: hidapi lists {} HID collection(s)", listed.size());
    for (const hid::HidDeviceEntry& entry : listed) {
      spdlog::debug("inputd: hidapi: {} {:04x}:{:04x} usage 0x{:04x}:0x{:04x} \"{}\"", entry.path,
                    entry.vendor_id, entry.product_id, entry.usage_page, entry.usage,
                    entry.product);
    }
    return listed;
  } catch (const std::runtime_error& error) {
    spdlog::warn("inputd: {}", error.what());
  }
#else
  spdlog::debug("inputd: built without hidapi: no HID controllers");
#endif
  return {};
}

std::unique_ptr<hid::ReportReader> open_hid_device(const std::string& path) {
#ifdef HATCHLIGHT_HAVE_HIDAPI
  return hid::HidapiDevice::open_path(path);
#else
  throw std::runtime_error("hid: cannot open " + path + ": built without hidapi");
#endif
}

}  // namespace

DeviceSet::DeviceSet(DeviceConfig config, std::int64_t now_ns) : config_(std::move(config)) {
  for (const GpioKnobDevice& device : config_.gpio)
    slots_.push_back({"gpio." + device.name, nullptr});
  for (const HidControllerDevice& device : config_.hid)
    slots_.push_back({"hid." + device.name, nullptr});
  for (const EvdevInputDevice& device : config_.evdev)
    slots_.push_back({"evdev." + device.name, nullptr});
#ifdef HATCHLIGHT_HAVE_UDEV
  try {
    monitor_ = std::make_unique<hotplug::UdevMonitor>();
  } catch (const std::runtime_error& error) {
    spdlog::warn("inputd: {}; looking for missing devices every {} s instead", error.what(),
                 kRescanIntervalNs / 1'000'000'000);
  }
#endif
  rescan(now_ns);
}

DeviceSet::~DeviceSet() = default;

void DeviceSet::append_poll_fds(std::vector<pollfd>& fds) const {
  for (const Slot& slot : slots_) {
    if (!slot.source) continue;
    for (int fd : slot.source->fds()) fds.push_back({fd, POLLIN, 0});
  }
#ifdef HATCHLIGHT_HAVE_UDEV
  if (monitor_) fds.push_back({monitor_->fd(), POLLIN, 0});
#endif
}

std::vector<mapping::TimedInput> DeviceSet::service(std::span<const pollfd> ready,
                                                    std::int64_t now_ns) {
  std::vector<mapping::TimedInput> out;
  auto take = [&](std::vector<mapping::TimedInput> inputs) {
    for (mapping::TimedInput& input : inputs) out.push_back(std::move(input));
  };
  std::size_t entry = 0;
  bool lost = false;
  for (Slot& slot : slots_) {
    if (!slot.source) continue;
    bool readable = false;
    for (std::size_t i = 0; i < slot.source->fds().size(); ++i, ++entry) {
      readable = readable || (entry < ready.size() && ready[entry].revents != 0);
    }
    if (readable) take(slot.source->on_readable(now_ns));
    take(slot.source->advance_to(now_ns));
    if (slot.source->gone()) {
      if (presence_.observe(slot.label, false))
        spdlog::warn("inputd: {} unplugged ({})", slot.label, slot.source->node());
      slot.source.reset();
      lost = true;
    }
  }
  bool hotplugged = false;
#ifdef HATCHLIGHT_HAVE_UDEV
  if (monitor_ && entry < ready.size() && ready[entry].revents != 0) {
    for (const hotplug::DeviceChange& change : monitor_->drain()) {
      spdlog::debug("inputd: udev {} {} {}", change.action, change.subsystem, change.devnode);
      hotplugged = hotplugged || change.action == "add";
    }
  }
#endif
  const bool periodic = !monitor_ && next_rescan_ns_ != 0 && now_ns >= next_rescan_ns_;
  if (hotplugged || periodic || (lost && !monitor_)) rescan(now_ns);
  return out;
}

std::optional<std::int64_t> DeviceSet::next_deadline_ns() const {
  std::optional<std::int64_t> next;
  auto earliest = [&](std::optional<std::int64_t> t) {
    if (t && (!next || *t < *next)) next = t;
  };
  for (const Slot& slot : slots_) {
    if (slot.source) earliest(slot.source->next_deadline_ns());
  }
  if (!monitor_ && next_rescan_ns_ != 0) earliest(next_rescan_ns_);
  return next;
}

std::vector<control::DevicePresence> DeviceSet::devices() const {
  std::vector<control::DevicePresence> devices;
  for (const Slot& slot : slots_) devices.push_back({slot.label, slot.source != nullptr});
  return devices;
}

void DeviceSet::rescan(std::int64_t now_ns) {
  std::size_t index = 0;
  bool missing = false;
  auto open_slot = [&](auto open, const auto& device) {
    Slot& slot = slots_[index++];
    if (slot.source) return;
    Reasons why;
    slot.source = open(device, why);
    const std::optional<hotplug::PresenceChange> change =
        presence_.observe(slot.label, slot.source != nullptr);
    if (slot.source) {
      if (change) spdlog::info("inputd: {} on {}", slot.label, slot.source->node());
      slot.explained.clear();
      return;
    }
    missing = true;
    if (change) spdlog::warn("inputd: {} absent; waiting for it", slot.label);
    if (why.empty()) why.push_back("no matching device is present");
    if (why == slot.explained) return;
    for (const std::string& reason : why) spdlog::info("inputd: {}: {}", slot.label, reason);
    slot.explained = std::move(why);
  };
  for (const auto& device : config_.gpio)
    open_slot([&](const auto& d, Reasons& why) { return open_gpio(d, why); }, device);
  std::optional<std::vector<hid::HidDeviceEntry>> hid_devices;  // listed once, when needed
  for (const auto& device : config_.hid) {
    open_slot(
        [&](const auto& d, Reasons& why) {
          if (!hid_devices) hid_devices = enumerate_hid();
          return open_hid(d, *hid_devices, why);
        },
        device);
  }
  for (const auto& device : config_.evdev)
    open_slot([&](const auto& d, Reasons& why) { return open_evdev(d, why); }, device);
  next_rescan_ns_ = missing ? now_ns + kRescanIntervalNs : 0;
}

bool DeviceSet::node_in_use(const std::string& node) const {
  return std::any_of(slots_.begin(), slots_.end(),
                     [&](const Slot& slot) { return slot.source && slot.source->node() == node; });
}

std::unique_ptr<EventSource> DeviceSet::open_gpio([[maybe_unused]] const GpioKnobDevice& device,
                                                  Reasons& why) const {
#ifdef HATCHLIGHT_HAVE_GPIOD
  try {
    return std::make_unique<GpioKnobSource>(device);
  } catch (const std::runtime_error& error) {  // the chip absent or refused, a line busy
    why.push_back(error.what());
    return nullptr;
  }
#else
  why.push_back("this build has no GPIO support (libgpiod was not found when it was built)");
  return nullptr;
#endif
}

std::unique_ptr<EventSource> DeviceSet::open_hid(const HidControllerDevice& device,
                                                 std::span<const hid::HidDeviceEntry> enumerated,
                                                 Reasons& why) const {
  for (const HidCandidate& candidate : hid_candidates(device, enumerated)) {
    if (node_in_use(candidate.path)) continue;
    try {
      hid::ReportDescriptor descriptor =
          hid::parse_report_descriptor(hid::read_sysfs_report_descriptor(candidate.path));
      std::optional<std::vector<hid::HidRoute>> routes =
          hid_routes_for(device, descriptor, candidate.vendor_id, candidate.product_id);
      if (!routes) {
        why.push_back(candidate.describe() + ": reports none of the configured usages");
        continue;
      }
      spdlog::debug("inputd: hid.{}: opening {}", device.name, candidate.describe());
      return std::make_unique<HidSource>(open_hid_device(candidate.path), candidate.path,
                                         std::move(descriptor), std::move(*routes));
    } catch (const std::runtime_error& error) {  // no permission, or a descriptor we cannot parse
      why.push_back(candidate.describe() + ": " + error.what());
    }
  }
  return nullptr;
}

std::unique_ptr<EventSource> DeviceSet::open_evdev(const EvdevInputDevice& device,
                                                   Reasons& why) const {
  for (const std::string& path : hotplug::list_device_nodes("/dev/input", "event")) {
    if (node_in_use(path)) continue;
    try {
      evdev::EvdevNode node(path);
      if (!evdev_matches(device, node.info())) continue;
      if (device.grab) node.grab();
      evdev::EvdevRoutes routes = evdev_routes_for(device, node.info());
      return std::make_unique<EvdevSource>(std::move(node), std::move(routes));
    } catch (const std::runtime_error& error) {  // no permission, or grabbed by another program
      why.push_back(error.what());               // names the node
    }
  }
  return nullptr;
}

}  // namespace hatchlight::inputd
