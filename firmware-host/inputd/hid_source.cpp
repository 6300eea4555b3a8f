#include "inputd/hid_source.h"

#include <spdlog/spdlog.h>

#include "hid/report_decoder.h"
#include "inputd/device_quirks.h"

namespace hatchlight::inputd {

std::optional<std::vector<hid::HidRoute>> hid_routes_for(const HidControllerDevice& device,
                                                         const hid::ReportDescriptor& descriptor,
                                                         std::uint16_t vendor_id,
                                                         std::uint16_t product_id) {
  if (device.vendor_id && (*device.vendor_id != vendor_id || *device.product_id != product_id))
    return std::nullopt;
  std::vector<hid::HidRoute> routes;
  bool any_declared = false;
  for (const HidUsageInput& usage : device.usages) {
    any_declared = any_declared || hid::declares_input_usage(descriptor, usage.usage);
    hid::HidRoute route{.usage = usage.usage, .input = usage.input};
    if (const DeviceQuirk* quirk = find_quirk(vendor_id, product_id, usage.usage)) {
      route.counts_per_detent = quirk->counts_per_detent;
      route.wrap_modulus = quirk->wrap_modulus;
    }
    routes.push_back(std::move(route));
  }
  if (!any_declared) return std::nullopt;
  return routes;
}

HidSource::HidSource(hid::HidrawNode node, hid::ReportDescriptor descriptor,
                     std::vector<hid::HidRoute> routes)
    : node_(std::move(node)),
      descriptor_(std::move(descriptor)),
      inputs_(descriptor_, std::move(routes)) {}

std::vector<mapping::TimedInput> HidSource::on_readable(std::int64_t now_ns) {
  std::vector<mapping::TimedInput> out;
  for (;;) {
    hid::HidrawRead read = node_.read();
    if (std::holds_alternative<hid::HidrawNothing>(read)) return out;
    if (std::holds_alternative<hid::HidrawGone>(read)) {
      gone_ = true;
      return out;
    }
    const auto& report = std::get<std::vector<std::uint8_t>>(read);
    try {
      for (mapping::TimedInput& input :
           inputs_.on_report(hid::decode_input_report(descriptor_, report), now_ns)) {
        out.push_back(std::move(input));
      }
    } catch (const hid::ReportDecodeError& error) {
      if (!warned_bad_report_)
        spdlog::warn("hid: {}: report ignored: {}", node_.info().path, error.what());
      warned_bad_report_ = true;
    }
  }
}

}  // namespace hatchlight::inputd
