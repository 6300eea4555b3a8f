// The hidapi backend needs a HID device; CI has none, so the device test skips.
#include "hid/hidapi_device.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "hid/report_descriptor.h"

namespace hatchlight::hid {
namespace {

TEST(HidapiDevice, DescriptorComesFromSysfsBesideTheHidrawNode) {
  EXPECT_EQ(hidraw_report_descriptor_path("/dev/hidraw3"),
            "/sys/class/hidraw/hidraw3/device/report_descriptor");
}

TEST(HidapiDevice, MissingDeviceIsAClearError) {
  EXPECT_THROW(HidapiDevice::open_path("/dev/no-such-hidraw"), std::runtime_error);
}

// On a bench machine: HATCHLIGHT_TEST_HID=/dev/hidrawN names a connected device.
TEST(HidapiDevice, OpensParsesAndReadsAConnectedDevice) {
  const char* path = std::getenv("HATCHLIGHT_TEST_HID");
  if (path == nullptr)
    GTEST_SKIP() << "set HATCHLIGHT_TEST_HID=/dev/hidrawN to test with a connected HID device";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " does not exist";
  HidapiDevice device = HidapiDevice::open_path(path);
  const ReportDescriptor descriptor = parse_report_descriptor(device.read_report_descriptor());
  EXPECT_FALSE(descriptor.reports.empty());
  EXPECT_FALSE(std::holds_alternative<DeviceGone>(device.read()));
}

}  // namespace
}  // namespace hatchlight::hid
