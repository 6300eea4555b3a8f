#pragma once
// libudev monitor for the subsystems inputd reads (hidraw, input, gpio): its fd joins the
// daemon's poll() loop; readable means a device came or went and a rescan is due. Events are
// received after udev's rules ran, so a new node already has its group permissions.
// Built only with libudev.
#include <string>
#include <vector>

struct udev;
struct udev_monitor;

namespace hatchlight::hotplug {

struct DeviceChange {
  std::string action;  // "add", "remove", "change", ...
  std::string subsystem;
  std::string devnode;  // empty for devices without a node
};

class UdevMonitor {
 public:
  // Throws std::runtime_error when the netlink monitor cannot be set up.
  UdevMonitor();
  ~UdevMonitor();
  UdevMonitor(const UdevMonitor&) = delete;
  UdevMonitor& operator=(const UdevMonitor&) = delete;

  int fd() const;
  // Every change pending now.
  std::vector<DeviceChange> drain();

 private:
  udev* udev_ = nullptr;
  udev_monitor* monitor_ = nullptr;
};

}  // namespace hatchlight::hotplug
