#include "inputd/hid_matching.h"

#include <algorithm>

#include <fmt/format.h>

#include "inputd/device_quirks.h"

namespace hatchlight::inputd {

namespace {

bool ids_fit(const HidControllerDevice& device, std::uint16_t vendor_id, std::uint16_t product_id) {
  return !device.vendor_id || (*device.vendor_id == vendor_id && *device.product_id == product_id);
}

}  // namespace

std::string HidCandidate::describe() const {
  std::string text = fmt::format("{} ({:04x}:{:04x}", path, vendor_id, product_id);
  if (!product.empty()) text += " \"" + product + "\"";
  if (interface_number >= 0) text += ", interface " + std::to_string(interface_number);
  for (std::size_t i = 0; i < collections.size(); ++i) {
    text += i == 0 ? ", collections " : " ";
    text += fmt::format("0x{:04x}:0x{:04x}", collections[i].first, collections[i].second);
  }
  return text + ")";
}

std::vector<HidCandidate> hid_candidates(const HidControllerDevice& device,
                                         std::span<const hid::HidDeviceEntry> entries) {
  std::vector<HidCandidate> candidates;
  for (const hid::HidDeviceEntry& entry : entries) {
    if (entry.path.empty() || !ids_fit(device, entry.vendor_id, entry.product_id)) continue;
    auto same = std::find_if(candidates.begin(), candidates.end(),
                             [&](const HidCandidate& c) { return c.path == entry.path; });
    if (same == candidates.end()) {
      candidates.push_back({.path = entry.path,
                            .vendor_id = entry.vendor_id,
                            .product_id = entry.product_id,
                            .product = entry.product,
                            .interface_number = entry.interface_number,
                            .collections = {}});
      same = candidates.end() - 1;
    }
    same->collections.emplace_back(entry.usage_page, entry.usage);
  }
  return candidates;
}

std::optional<std::vector<hid::HidRoute>> hid_routes_for(const HidControllerDevice& device,
                                                         const hid::ReportDescriptor& descriptor,
                                                         std::uint16_t vendor_id,
                                                         std::uint16_t product_id) {
  if (!ids_fit(device, vendor_id, product_id)) return std::nullopt;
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

}  // namespace hatchlight::inputd
