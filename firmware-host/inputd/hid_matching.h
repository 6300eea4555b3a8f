#pragma once
// Which HID controllers are a configured [hid.NAME] device. Pure, in two steps: the
// enumeration's entries (ids, path) give the candidates; a candidate's report descriptor then
// says whether it reports a configured usage, and gives the routes, quirks applied.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hid/hid_device_entry.h"
#include "hid/hid_inputs.h"
#include "hid/report_descriptor.h"
#include "inputd/device_config.h"

namespace hatchlight::inputd {

// One device node of an enumeration, its entries (one per top-level collection) folded.
struct HidCandidate {
  std::string path;
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::string product;
  int interface_number = -1;
  std::vector<std::pair<std::uint16_t, std::uint16_t>> collections;  // usage page, usage

  // For logs: "/dev/hidraw3 (045e:091b "Surface Dial", interface 0, collections 0x0001:0x000e)".
  std::string describe() const;
};

// The nodes whose ids fit `device` (any ids when it names none), in enumeration order.
std::vector<HidCandidate> hid_candidates(const HidControllerDevice& device,
                                         std::span<const hid::HidDeviceEntry> entries);

// The routes `device` gets on a controller with this descriptor and these ids, quirks
// applied; std::nullopt when the controller is not the configured one (other ids, or none
// of the configured usages).
std::optional<std::vector<hid::HidRoute>> hid_routes_for(const HidControllerDevice& device,
                                                         const hid::ReportDescriptor& descriptor,
                                                         std::uint16_t vendor_id,
                                                         std::uint16_t product_id);

}  // namespace hatchlight::inputd
