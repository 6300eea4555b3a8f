#include "control/util/service_notifier.h"

#include "control/util/monotonic_clock.h"

#ifdef HATCHLIGHT_HAVE_SYSTEMD
#include <systemd/sd-daemon.h>
#endif

namespace hatchlight::util {

#ifdef HATCHLIGHT_HAVE_SYSTEMD
ServiceNotifier::ServiceNotifier() {
  uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_interval_ns_ = usec * 1000 / 2;
  last_ping_ns_ = control::monotonic_ns();
}
void ServiceNotifier::ready() { sd_notify(0, "READY=1"); }
void ServiceNotifier::reloading() { sd_notify(0, "RELOADING=1"); }
void ServiceNotifier::stopping() { sd_notify(0, "STOPPING=1"); }
void ServiceNotifier::ping_if_due() {
  if (watchdog_interval_ns_ == 0) return;
  uint64_t now = control::monotonic_ns();
  if (now - last_ping_ns_ < watchdog_interval_ns_) return;
  sd_notify(0, "WATCHDOG=1");
  last_ping_ns_ = now;
}
#else
ServiceNotifier::ServiceNotifier() = default;
void ServiceNotifier::ready() {}
void ServiceNotifier::reloading() {}
void ServiceNotifier::stopping() {}
void ServiceNotifier::ping_if_due() {}
#endif

int ServiceNotifier::poll_timeout_ms() const {
  if (watchdog_interval_ns_ == 0) return -1;
  uint64_t elapsed = control::monotonic_ns() - last_ping_ns_;
  if (elapsed >= watchdog_interval_ns_) return 0;
  return int((watchdog_interval_ns_ - elapsed) / 1000000) + 1;
}

}  // namespace hatchlight::util
