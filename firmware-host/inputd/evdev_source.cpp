#include "inputd/evdev_source.h"

#include <linux/input-event-codes.h>

#include "inputd/device_quirks.h"

namespace hatchlight::inputd {

bool evdev_matches(const EvdevInputDevice& device, const evdev::EvdevInfo& info) {
  if (!device.device_name.empty() && device.device_name != info.name) return false;
  if (device.vendor_id &&
      (*device.vendor_id != info.vendor_id || *device.product_id != info.product_id))
    return false;
  return true;
}

evdev::EvdevRoutes evdev_routes_for(const EvdevInputDevice& device, const evdev::EvdevInfo& info) {
  evdev::EvdevRoutes routes{.turn_input = device.turn_input,
                            .turn_axes = {REL_DIAL, REL_WHEEL, REL_X},
                            .button_input = device.button_input};
  if (const DeviceQuirk* quirk = find_quirk(info.vendor_id, info.product_id, 0)) {
    if (quirk->counts_per_detent > 0.0)
      routes.counts_per_detent = static_cast<std::int32_t>(quirk->counts_per_detent);
    routes.invert = quirk->invert;
  }
  return routes;
}

std::vector<mapping::TimedInput> EvdevSource::on_readable(std::int64_t) {
  evdev::EvdevRead read = node_.read();
  if (std::holds_alternative<evdev::EvdevGone>(read)) {
    gone_ = true;
    return {};
  }
  return inputs_.on_events(std::get<std::vector<evdev::EvdevEvent>>(read));
}

}  // namespace hatchlight::inputd
