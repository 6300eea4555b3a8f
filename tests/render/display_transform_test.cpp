// Rotation and mirror on the offscreen platform, pixel-exact: what `render --rotation 90` writes
// at 160×90 is the 90×160 portrait picture (as an unturned 90×160 render draws it) turned 90°
// counter-clockwise, and `--mirror horizontal` is the unmirrored frame's left-right mirror. The
// turns are written out here, apart from platform::turn_rgba.
#include <gtest/gtest.h>

#include "kiosk/exhibit.h"

namespace hatchlight {
namespace {

constexpr int kWidthPx = 160;
constexpr int kHeightPx = 90;

struct Shown {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgba;  // rows bottom to top
  std::uint32_t at(int x, int y) const {
    const std::size_t i = (std::size_t(y) * std::size_t(width_px) + std::size_t(x)) * 4;
    return std::uint32_t(rgba[i]) | std::uint32_t(rgba[i + 1]) << 8 |
           std::uint32_t(rgba[i + 2]) << 16 | std::uint32_t(rgba[i + 3]) << 24;
  }
};

// The default exhibit's first frame as the display shows it (what `render` writes).
Shown render_shown(int width_px, int height_px, platform::DisplayTransform transform) {
  app::ExhibitOptions options;
  options.platform = platform::PlatformKind::Surfaceless;
  options.display.offscreen = {width_px, height_px};
  options.display.transform = transform;
  app::Exhibit exhibit = app::open_exhibit(options);
  exhibit.renderer->render(exhibit.controls);
  const platform::Picture picture = app::picture_of(*exhibit.renderer);
  exhibit.display->present(picture);
  return {exhibit.display->width_px(), exhibit.display->height_px(),
          exhibit.display->read_shown_rgba(picture)};
}

// A frame that could hide a wrong turn (blank, or the same mirrored) would pass anything.
void expect_asymmetric(const Shown& frame) {
  bool left_right_differ = false, top_bottom_differ = false;
  for (int y = 0; y < frame.height_px; ++y) {
    for (int x = 0; x < frame.width_px; ++x) {
      left_right_differ |= frame.at(x, y) != frame.at(frame.width_px - 1 - x, y);
      top_bottom_differ |= frame.at(x, y) != frame.at(x, frame.height_px - 1 - y);
    }
  }
  EXPECT_TRUE(left_right_differ);
  EXPECT_TRUE(top_bottom_differ);
}

TEST(DisplayTransform, Rotation90IsThePortraitPictureTurnedCounterClockwise) {
  const Shown portrait = render_shown(kHeightPx, kWidthPx, {});
  expect_asymmetric(portrait);
  const Shown turned = render_shown(kWidthPx, kHeightPx, {90, platform::Mirror::None});
  ASSERT_EQ(turned.width_px, kWidthPx);
  ASSERT_EQ(turned.height_px, kHeightPx);
  // Turned counter-clockwise, the portrait's right column is the top row: the scan-out's
  // pixel (x, y) (y up) is the portrait's (y, 159 − x).
  int wrong = 0;
  for (int y = 0; y < kHeightPx; ++y) {
    for (int x = 0; x < kWidthPx; ++x) {
      wrong += turned.at(x, y) != portrait.at(y, kWidthPx - 1 - x);
    }
  }
  EXPECT_EQ(wrong, 0) << "of " << kWidthPx * kHeightPx << " pixels";
}

TEST(DisplayTransform, MirrorHorizontalIsTheUnmirroredFrameLeftRight) {
  const Shown plain = render_shown(kWidthPx, kHeightPx, {});
  expect_asymmetric(plain);
  const Shown mirrored = render_shown(kWidthPx, kHeightPx, {0, platform::Mirror::Horizontal});
  int wrong = 0;
  for (int y = 0; y < kHeightPx; ++y) {
    for (int x = 0; x < kWidthPx; ++x) {
      wrong += mirrored.at(x, y) != plain.at(kWidthPx - 1 - x, y);
    }
  }
  EXPECT_EQ(wrong, 0) << "of " << kWidthPx * kHeightPx << " pixels";
}

TEST(DisplayTransform, Rotation270MirroredVerticallyIsThePortraitsTranspose) {
  // Turned clockwise (the portrait's left column on top), then top and bottom swapped: the
  // scan-out's (x, y) is the portrait's (y, x).
  const Shown portrait = render_shown(kHeightPx, kWidthPx, {});
  const Shown turned = render_shown(kWidthPx, kHeightPx, {270, platform::Mirror::Vertical});
  int wrong = 0;
  for (int y = 0; y < kHeightPx; ++y) {
    for (int x = 0; x < kWidthPx; ++x) wrong += turned.at(x, y) != portrait.at(y, x);
  }
  EXPECT_EQ(wrong, 0) << "of " << kWidthPx * kHeightPx << " pixels";
}

}  // namespace
}  // namespace hatchlight
