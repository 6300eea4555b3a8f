// Picking configured HID controllers from an enumeration, with generated entries shaped like
// hidapi's (hidraw backend: one entry per top-level collection).
#include "inputd/hid_matching.h"

#include <gtest/gtest.h>

namespace hatchlight::inputd {
namespace {

const std::vector<hid::HidDeviceEntry> kEnumerated = {
    {.path = "/dev/hidraw0",
     .vendor_id = 0x046d,
     .product_id = 0xc52b,
     .usage_page = 0x01,
     .usage = 0x06,
     .product = "USB Receiver",
     .interface_number = 0},
    {.path = "/dev/hidraw1",
     .vendor_id = 0x045e,
     .product_id = 0x091b,
     .usage_page = 0x01,
     .usage = 0x0e,
     .product = "Surface Dial System Multi Axis",
     .interface_number = -1},
    {.path = "/dev/hidraw1",
     .vendor_id = 0x045e,
     .product_id = 0x091b,
     .usage_page = 0x0d,
     .usage = 0x21,
     .product = "Surface Dial System Multi Axis",
     .interface_number = -1},
    {.path = "", .vendor_id = 0x045e, .product_id = 0x091b},  // hidapi gave no path: unusable
    {.path = "/dev/hidraw2",
     .vendor_id = 0x28bd,
     .product_id = 0x0202,
     .usage_page = 0x01,
     .usage = 0x02,
     .product = "ACK05",
     .interface_number = 2},
};

std::vector<std::string> paths(const std::vector<HidCandidate>& candidates) {
  std::vector<std::string> out;
  for (const HidCandidate& candidate : candidates) out.push_back(candidate.path);
  return out;
}

TEST(HidMatching, WithoutIdsEveryNodeIsACandidateOnceInEnumerationOrder) {
  const HidControllerDevice any{.name = "dial"};
  EXPECT_EQ(paths(hid_candidates(any, kEnumerated)),
            (std::vector<std::string>{"/dev/hidraw0", "/dev/hidraw1", "/dev/hidraw2"}));
}

TEST(HidMatching, IdsPickThatControllerAndItsCollectionsFold) {
  const HidControllerDevice surface{.name = "dial", .vendor_id = 0x045e, .product_id = 0x091b};
  const std::vector<HidCandidate> candidates = hid_candidates(surface, kEnumerated);
  ASSERT_EQ(candidates.size(), 1u);
  EXPECT_EQ(candidates[0].path, "/dev/hidraw1");
  EXPECT_EQ(candidates[0].collections,
            (std::vector<std::pair<std::uint16_t, std::uint16_t>>{{0x01, 0x0e}, {0x0d, 0x21}}));
  EXPECT_EQ(candidates[0].describe(),
            "/dev/hidraw1 (045e:091b \"Surface Dial System Multi Axis\", collections "
            "0x0001:0x000e 0x000d:0x0021)");
}

TEST(HidMatching, OtherIdsGiveNoCandidate) {
  const HidControllerDevice absent{.name = "dial", .vendor_id = 0x077d, .product_id = 0x0410};
  EXPECT_TRUE(hid_candidates(absent, kEnumerated).empty());
  const HidControllerDevice other_product{.name = "dial", .vendor_id = 0x045e, .product_id = 1};
  EXPECT_TRUE(hid_candidates(other_product, kEnumerated).empty());
}

TEST(HidMatching, DescribeNamesTheUsbInterface) {
  const HidControllerDevice xp_pen{.name = "wheel", .vendor_id = 0x28bd, .product_id = 0x0202};
  const std::vector<HidCandidate> candidates = hid_candidates(xp_pen, kEnumerated);
  ASSERT_EQ(candidates.size(), 1u);
  EXPECT_EQ(candidates[0].describe(),
            "/dev/hidraw2 (28bd:0202 \"ACK05\", interface 2, collections 0x0001:0x0002)");
}

}  // namespace
}  // namespace hatchlight::inputd
