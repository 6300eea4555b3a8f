#pragma once
// One entry of a HID enumeration, a plain copy of what hidapi's hid_enumerate lists (so the
// matching that picks configured controllers is pure and tests give it generated entries).
// The hidraw backend lists a device once per top-level collection: several entries may share
// a path.
#include <cstdint>
#include <string>

namespace hatchlight::hid {

struct HidDeviceEntry {
  std::string path;  // "/dev/hidraw3"
  std::uint16_t vendor_id = 0;
  std::uint16_t product_id = 0;
  std::uint16_t usage_page = 0;  // of the top-level collection
  std::uint16_t usage = 0;
  std::string product = {};   // the product string, non-ASCII as '?'; may be empty
  int interface_number = -1;  // USB interface; -1 when not USB (Bluetooth, I2C)
};

}  // namespace hatchlight::hid
