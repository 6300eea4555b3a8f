// Outlines (npr/outline_pass.h): ink-coloured, on surfaces, as wide in pixels as asked
// wherever they are, none on a floor seen at a grazing angle, switched by a control without
// redrawing the G-buffer.
#include <gtest/gtest.h>

#include "look_test_support.h"

namespace hatchlight::testing {
namespace {

// Pixels where `with` differs from `without` (the outline's own).
Mask difference(const InkedFrame& with, const InkedFrame& without, int width, int height) {
  Mask mask{width, height, std::vector<unsigned char>(size_t(width) * size_t(height), 0)};
  for (size_t i = 0; i < mask.bits.size(); ++i) {
    for (int c = 0; c < 3; ++c) mask.bits[i] |= with.rgba[i * 4 + c] != without.rgba[i * 4 + c];
  }
  return mask;
}

TEST(Outlines, InkOnSurfacesAtAConstantWidthInPixels) {
  app::Exhibit exhibit = open_test_exhibit("default", kWidth, kHeight,
                                           {"outline.enabled=false", "outline.width_px=2"});
  const InkedFrame plain = read_frame(exhibit);
  apply(exhibit, {"outline.enabled=true"});
  frame::PassesRun ran = exhibit.renderer->render(exhibit.controls);
  EXPECT_FALSE(ran.gbuffer || ran.visibility) << "an outline control re-inks only";
  const InkedFrame thin = read_frame(exhibit);
  apply(exhibit, {"outline.width_px=4"});
  const InkedFrame thick = read_frame(exhibit);

  const glm::vec3 ink = exhibit.renderer->style().ink_srgb * 255.0f;
  const Mask thin_lines = difference(thin, plain, kWidth, kHeight);
  const Mask thick_lines = difference(thick, plain, kWidth, kHeight);
  for (size_t i = 0; i < thick_lines.bits.size(); ++i) {
    if (!thick_lines.bits[i]) continue;
    ASSERT_GE(thick.visibility[i], 0.0f) << "outline off the surfaces at pixel " << i;
    for (int c = 0; c < 3; ++c)
      ASSERT_NEAR(float(thick.rgba[i * 4 + c]), ink[c], 1.0f) << "pixel " << i;
  }
  ASSERT_GT(thin_lines.count(), 200u) << "the knot and disc should be outlined";
  // Twice the width: about twice the pixels (lines of constant width in pixels, whatever
  // the depth; diagonal taps round to whole pixels, so 2 px lines are a little thinner).
  const double ratio = double(thick_lines.count()) / double(thin_lines.count());
  std::printf("outline pixels at 2 px: %zu, at 4 px: %zu (ratio %.2f)\n", thin_lines.count(),
              thick_lines.count(), ratio);
  EXPECT_GT(ratio, 1.6);
  EXPECT_LT(ratio, 2.6);
}

TEST(Outlines, NoFalseEdgesOnAFloorAtGrazingAngles) {
  // A 400 m floor from 0.4 m above it, looking almost along it: depth grows steeply up the
  // screen, but a plane has no edge except its far rim against the sky.
  const std::string scene = write_temp_scene(R"(
[camera]
eye_m = [0.0, 0.4, 0.0]
target_m = [0.0, 0.25, -10.0]
fov_y_deg = 50.0
near_m = 0.1
far_m = 500.0

[controls]
"light.elevation" = 40.0
"outline.width_px" = 2.0

[[object]]
name = "floor"
mesh = "plane"
size_x_m = 400.0
size_z_m = 400.0
casts_shadow = false
receives_shadow = true
)");
  app::Exhibit exhibit = open_test_exhibit(scene, kWidth, kHeight, {"outline.enabled=false"});
  const InkedFrame plain = read_frame(exhibit);
  apply(exhibit, {"outline.enabled=true"});
  const InkedFrame outlined = read_frame(exhibit);
  Mask background{kWidth, kHeight, std::vector<unsigned char>(size_t(kWidth) * kHeight, 0)};
  size_t floor_pixels = 0;
  for (size_t i = 0; i < background.bits.size(); ++i) {
    background.bits[i] = plain.visibility[i] < 0.0f;
    floor_pixels += !background.bits[i];
  }
  ASSERT_GT(floor_pixels, size_t(kWidth * kHeight / 3)) << "the floor should fill the lower frame";
  const Mask near_rim = background.dilated(3);
  const Mask lines = difference(outlined, plain, kWidth, kHeight);
  size_t false_edges = 0;
  for (size_t i = 0; i < lines.bits.size(); ++i) false_edges += lines.bits[i] && !near_rim.bits[i];
  EXPECT_EQ(false_edges, 0u) << "outline pixels on the open floor";
  EXPECT_GT(lines.count(), size_t(kWidth)) << "the far rim against the sky is a silhouette";
}

}  // namespace
}  // namespace hatchlight::testing
