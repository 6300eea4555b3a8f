#include "hotplug/udev_monitor.h"

#include <libudev.h>

#include <stdexcept>

namespace hatchlight::hotplug {

namespace {
constexpr const char* kSubsystems[] = {"hidraw", "input", "gpio"};

std::string text(const char* value) { return value != nullptr ? value : ""; }
}  // namespace

UdevMonitor::UdevMonitor() : udev_(udev_new()) {
  if (udev_ == nullptr) throw std::runtime_error("udev: udev_new failed");
  monitor_ = udev_monitor_new_from_netlink(udev_, "udev");
  bool ok = monitor_ != nullptr;
  for (const char* subsystem : kSubsystems) {
    ok = ok && udev_monitor_filter_add_match_subsystem_devtype(monitor_, subsystem, nullptr) >= 0;
  }
  if (!ok || udev_monitor_enable_receiving(monitor_) < 0) {
    if (monitor_ != nullptr) udev_monitor_unref(monitor_);
    udev_unref(udev_);
    throw std::runtime_error("udev: cannot monitor hidraw/input/gpio devices");
  }
}

UdevMonitor::~UdevMonitor() {
  udev_monitor_unref(monitor_);
  udev_unref(udev_);
}

int UdevMonitor::fd() const { return udev_monitor_get_fd(monitor_); }

std::vector<DeviceChange> UdevMonitor::drain() {
  std::vector<DeviceChange> changes;
  // The monitor's socket is non-blocking: receive returns nullptr once nothing is left.
  while (udev_device* device = udev_monitor_receive_device(monitor_)) {
    changes.push_back({text(udev_device_get_action(device)),
                       text(udev_device_get_subsystem(device)),
                       text(udev_device_get_devnode(device))});
    udev_device_unref(device);
  }
  return changes;
}

}  // namespace hatchlight::hotplug
