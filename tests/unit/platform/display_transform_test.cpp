// Rotation and mirror: the turn pinned on a 3×2 picture written out by hand, the picture's
// size, and which turns a KMS plane's rotation property can do.
#include "platform/display_transform.h"

#include <gtest/gtest.h>

namespace hatchlight::platform {
namespace {

// A 3×2 picture, rows bottom to top; each pixel's four channels are its letter. On the screen
// (top row first) it reads
//   d e f
//   a b c
std::vector<std::uint8_t> picture() {
  std::vector<std::uint8_t> rgba;
  for (char letter : std::string("abcdef")) rgba.insert(rgba.end(), 4, std::uint8_t(letter));
  return rgba;
}

// The letters of an RGBA image, rows bottom to top.
std::string letters(const std::vector<std::uint8_t>& rgba) {
  std::string text;
  for (std::size_t i = 0; i < rgba.size(); i += 4) text += char(rgba[i]);
  return text;
}

std::string turned(int rotation_deg, Mirror mirror) {
  return letters(turn_rgba(picture(), {3, 2}, {rotation_deg, mirror}));
}

TEST(DisplayTransform, TurnsCounterClockwiseThenMirrorsTheScanOut) {
  EXPECT_EQ(turned(0, Mirror::None), "abcdef");
  // 90 on the screen:  f c / e b / d a  (top row first): the right column on top.
  EXPECT_EQ(turned(90, Mirror::None), "daebfc");
  EXPECT_EQ(turned(180, Mirror::None), "fedcba");      // c b a / f e d
  EXPECT_EQ(turned(270, Mirror::None), "cfbead");      // a d / b e / c f
  EXPECT_EQ(turned(0, Mirror::Horizontal), "cbafed");  // f e d / c b a
  EXPECT_EQ(turned(0, Mirror::Vertical), "defabc");    // a b c / d e f
  // Turned first, then left and right of the turned picture swapped: c f / b e / a d.
  EXPECT_EQ(turned(90, Mirror::Horizontal), "adbecf");
  EXPECT_EQ(turned(90, Mirror::Vertical), "fcebda");  // d a / e b / f c
}

TEST(DisplayTransform, QuarterTurnsDrawAPortraitPicture) {
  EXPECT_EQ(picture_size({1920, 1080}, {90, Mirror::None}), (PixelSize{1080, 1920}));
  EXPECT_EQ(picture_size({1920, 1080}, {270, Mirror::Horizontal}), (PixelSize{1080, 1920}));
  EXPECT_EQ(picture_size({1920, 1080}, {180, Mirror::Vertical}), (PixelSize{1920, 1080}));
  EXPECT_TRUE((DisplayTransform{0, Mirror::None}).identity());
  EXPECT_FALSE((DisplayTransform{0, Mirror::Horizontal}).identity());
}

TEST(DisplayTransform, NamesAndChoices) {
  EXPECT_EQ(parse_mirror("horizontal"), Mirror::Horizontal);
  EXPECT_EQ(parse_mirror("vertical"), Mirror::Vertical);
  EXPECT_EQ(parse_mirror("none"), Mirror::None);
  EXPECT_FALSE(parse_mirror("Horizontal"));
  EXPECT_FALSE(parse_mirror("x"));
  EXPECT_EQ(mirror_name(Mirror::Vertical), "vertical");
  for (int degrees : {0, 90, 180, 270}) EXPECT_TRUE(is_rotation(degrees));
  for (int degrees : {-90, 45, 360}) EXPECT_FALSE(is_rotation(degrees));
}

// vc4 (Raspberry Pi 4) lists rotate-0, rotate-180, reflect-x and reflect-y on its planes.
constexpr std::uint64_t kVc4Rotations = kDrmRotate0 | kDrmRotate180 | kDrmReflectX | kDrmReflectY;
// A plane with every rotation and reflect-x (as some Intel and Rockchip planes list).
constexpr std::uint64_t kAllRotationsReflectX =
    kDrmRotate0 | kDrmRotate90 | kDrmRotate180 | kDrmRotate270 | kDrmReflectX;

TEST(PlaneRotation, UsesThePlaneOnlyForValuesItLists) {
  EXPECT_EQ(plane_rotation_value({0, Mirror::None}, kVc4Rotations), kDrmRotate0);
  EXPECT_EQ(plane_rotation_value({180, Mirror::None}, kVc4Rotations), kDrmRotate180);
  EXPECT_EQ(plane_rotation_value({0, Mirror::Horizontal}, kVc4Rotations),
            kDrmRotate0 | kDrmReflectX);
  EXPECT_EQ(plane_rotation_value({0, Mirror::Vertical}, kVc4Rotations), kDrmRotate0 | kDrmReflectY);
  EXPECT_FALSE(plane_rotation_value({90, Mirror::None}, kVc4Rotations));
  EXPECT_FALSE(plane_rotation_value({270, Mirror::Horizontal}, kVc4Rotations));
  // No rotation property at all: even the identity is not the plane's.
  EXPECT_FALSE(plane_rotation_value({0, Mirror::None}, 0));
}

TEST(PlaneRotation, TakesTheOtherSpellingAndDrmsReflectBeforeRotate) {
  // rotate-180 is reflect-x | reflect-y for a plane that lists no rotate-180.
  EXPECT_EQ(plane_rotation_value({180, Mirror::None}, kDrmRotate0 | kDrmReflectX | kDrmReflectY),
            kDrmRotate0 | kDrmReflectX | kDrmReflectY);
  // A half turn mirrored top-bottom is a left-right mirror: reflect-x alone.
  EXPECT_EQ(plane_rotation_value({180, Mirror::Vertical}, kVc4Rotations),
            kDrmRotate0 | kDrmReflectX);
  EXPECT_EQ(plane_rotation_value({90, Mirror::None}, kAllRotationsReflectX), kDrmRotate90);
  // Turned 90 then mirrored left-right = reflected left-right then turned 270 (DRM's order).
  EXPECT_EQ(plane_rotation_value({90, Mirror::Horizontal}, kAllRotationsReflectX),
            kDrmRotate270 | kDrmReflectX);
  EXPECT_EQ(plane_rotation_value({270, Mirror::Horizontal}, kAllRotationsReflectX),
            kDrmRotate90 | kDrmReflectX);
  // Mirrored top-bottom after a 90 turn = reflected left-right, then turned 90.
  EXPECT_EQ(plane_rotation_value({90, Mirror::Vertical}, kAllRotationsReflectX),
            kDrmRotate90 | kDrmReflectX);
}

}  // namespace
}  // namespace hatchlight::platform
