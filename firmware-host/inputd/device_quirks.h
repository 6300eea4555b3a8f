#pragma once
// What particular controllers need beyond their descriptors, as one table of data
// (device_quirks.cpp): a counts-per-detent the descriptor does not tell, an absolute field
// that is really a wrapping counter, a reversed direction. Adding a controller adds a row.
#include <cstdint>
#include <span>
#include <string_view>

#include "hid/report_descriptor.h"

namespace hatchlight::inputd {

struct DeviceQuirk {
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  hid::ExtendedUsage usage = 0;    // HID: the usage it concerns; evdev rows: 0 (the turn axis)
  double counts_per_detent = 0.0;  // 0: as the descriptor says
  std::int64_t wrap_modulus = 0;   // 0: not a wrapping counter
  bool invert = false;
  std::string_view why;
};

std::span<const DeviceQuirk> device_quirks();
// The row for this controller and usage, or nullptr.
const DeviceQuirk* find_quirk(std::uint16_t vendor_id, std::uint16_t product_id,
                              hid::ExtendedUsage usage);

}  // namespace hatchlight::inputd
