#pragma once
// Tells systemd (Type=notify) that a service is up, reloading or stopping, and keeps its
// watchdog fed; both programs' services use it. Without libsystemd in the build, or outside
// systemd, it does nothing.
#include <cstdint>

namespace hatchlight::util {

class ServiceNotifier {
 public:
  ServiceNotifier();
  void ready();
  // Re-reading its settings (systemctl reload waits for the ready() that follows).
  void reloading();
  void stopping();
  // How long poll() may sleep before the next watchdog ping is due; -1 = no watchdog.
  int poll_timeout_ms() const;
  void ping_if_due();

 private:
  uint64_t watchdog_interval_ns_ = 0;  // half of WATCHDOG_USEC: ping twice per period
  uint64_t last_ping_ns_ = 0;
};

}  // namespace hatchlight::util
