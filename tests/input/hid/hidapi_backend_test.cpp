// The hidapi backend against the real library. CI has no HID device, so the test of a
// connected device skips.
#include "hid/hidapi_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "hid/report_descriptor.h"
#include "hid/sysfs_report_descriptor.h"

namespace hatchlight::hid {
namespace {

TEST(HidapiBackend, OpeningAMissingDeviceIsAnErrorNamingIt) {
  try {
    HidapiDevice::open_path("/dev/no-such-hidraw");
    FAIL() << "opened a device that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/dev/no-such-hidraw"), std::string::npos)
        << error.what();
  }
}

TEST(HidapiBackend, EnumerationListsOnlyHidrawNodes) {
  for (const HidDeviceEntry& entry : enumerate_hid_devices())
    EXPECT_EQ(entry.path.rfind("/dev/hidraw", 0), 0u) << entry.path;
}

// On a bench machine: HATCHLIGHT_TEST_HID=/dev/hidrawN names a connected device.
TEST(HidapiBackend, EnumeratesOpensAndReadsAConnectedDevice) {
  const char* path = std::getenv("HATCHLIGHT_TEST_HID");
  if (path == nullptr)
    GTEST_SKIP() << "set HATCHLIGHT_TEST_HID=/dev/hidrawN to test with a connected HID device";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " does not exist";
  const std::vector<HidDeviceEntry> entries = enumerate_hid_devices();
  EXPECT_TRUE(std::any_of(entries.begin(), entries.end(),
                          [&](const HidDeviceEntry& entry) { return entry.path == path; }))
      << path << " not enumerated";
  const ReportDescriptor descriptor = parse_report_descriptor(read_sysfs_report_descriptor(path));
  EXPECT_FALSE(descriptor.reports.empty());
  std::unique_ptr<HidapiDevice> device = HidapiDevice::open_path(path);
  EXPECT_FALSE(
      std::holds_alternative<DeviceGone>(device->read_report(std::chrono::milliseconds(100))));
}

}  // namespace
}  // namespace hatchlight::hid
