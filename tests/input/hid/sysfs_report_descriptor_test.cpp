#include "hid/sysfs_report_descriptor.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hatchlight::hid {
namespace {

TEST(SysfsReportDescriptor, LivesInSysfsBesideTheHidrawNode) {
  EXPECT_EQ(hidraw_report_descriptor_path("/dev/hidraw3"),
            "/sys/class/hidraw/hidraw3/device/report_descriptor");
}

TEST(SysfsReportDescriptor, AMissingNodeIsAnErrorNamingTheFile) {
  try {
    read_sysfs_report_descriptor("/dev/hidraw-none");
    FAIL() << "read a descriptor of a node that does not exist";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/sys/class/hidraw/hidraw-none/device"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace hatchlight::hid
