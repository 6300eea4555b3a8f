#include <gtest/gtest.h>

#include <fstream>

#include "hotplug/device_nodes.h"
#include "socket_test_support.h"

namespace hatchlight::hotplug {
namespace {

TEST(DeviceNodes, ListsByPrefixInNumberOrder) {
  control::testing_support::TempDir dir;
  for (const char* name : {"event10", "event2", "mouse0", "event0"})
    std::ofstream(dir.file(name)) << "";
  const std::string base = dir.file("");
  const std::vector<std::string> nodes =
      list_device_nodes(base.substr(0, base.size() - 1), "event");
  ASSERT_EQ(nodes.size(), 3u);
  EXPECT_TRUE(nodes[0].ends_with("/event0"));
  EXPECT_TRUE(nodes[1].ends_with("/event2"));
  EXPECT_TRUE(nodes[2].ends_with("/event10"));
  EXPECT_TRUE(list_device_nodes("/no/such/dir", "event").empty());
}

}  // namespace
}  // namespace hatchlight::hotplug
