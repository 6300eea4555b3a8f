#include "inputd/device_quirks.h"

#include <algorithm>
#include <array>

namespace hatchlight::inputd {

namespace {

using hid::extended_usage;
constexpr hid::ExtendedUsage kDial = extended_usage(hid::usage_pages::generic_desktop, 0x37);
constexpr hid::ExtendedUsage kWheel = extended_usage(hid::usage_pages::generic_desktop, 0x38);

constexpr std::array kQuirks = {
    DeviceQuirk{.vendor_id = 0x045e,
                .product_id = 0x091b,
                .usage = kDial,
                .counts_per_detent = 100.0,
                .why =
                    "Surface Dial: once the kernel sets its Resolution Multiplier to 3600 the Dial "
                    "counts tenths of a degree; 100 counts = 10 degrees, its haptic detent"},
    DeviceQuirk{.vendor_id = 0x256c,
                .product_id = 0x0064,
                .usage = kWheel,
                .wrap_modulus = 8,
                .why = "Huion KD200: the dial's Wheel is declared absolute 0..7, a ring position; "
                       "steps are its change mod 8"},
};

}  // namespace

std::span<const DeviceQuirk> device_quirks() { return kQuirks; }

const DeviceQuirk* find_quirk(std::uint16_t vendor_id, std::uint16_t product_id,
                              hid::ExtendedUsage usage) {
  const auto row = std::find_if(kQuirks.begin(), kQuirks.end(), [&](const DeviceQuirk& quirk) {
    return quirk.vendor_id == vendor_id && quirk.product_id == product_id && quirk.usage == usage;
  });
  return row == kQuirks.end() ? nullptr : &*row;
}

}  // namespace hatchlight::inputd
