#pragma once
// Tells systemd (Type=notify) that the kiosk is up and keeps its watchdog fed. Without
// libsystemd in the build, or outside systemd, it does nothing.
#include <cstdint>

namespace hatchlight::app {

class ServiceNotifier {
 public:
  ServiceNotifier();
  void ready();
  void stopping();
  // How long poll() may sleep before the next watchdog ping is due; -1 = no watchdog.
  int poll_timeout_ms() const;
  void ping_if_due();

 private:
  uint64_t watchdog_interval_ns_ = 0;  // half of WATCHDOG_USEC: ping twice per period
  uint64_t last_ping_ns_ = 0;
};

}  // namespace hatchlight::app
