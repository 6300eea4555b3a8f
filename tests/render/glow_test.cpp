// Glow (npr/glow_pass.h): a control lays a halo round the objects marked glow = true, in the
// style's glow colour, fading with distance from them; it re-inks only, and a scene with no
// glowing object is untouched.
#include <gtest/gtest.h>

#include <cmath>

#include "look_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kSphereId = 1;

std::string glow_scene(bool glows) {
  return std::string(R"(
[camera]
eye_m = [0.0, 3.0, 6.0]
target_m = [0.0, 0.8, 0.0]
fov_y_deg = 40.0

[controls]
"light.elevation" = 50.0
"outline.enabled" = false

[[object]]
name = "lamp"
mesh = "sphere"
radius_m = 0.6
translate_m = [0.0, 1.0, 0.0]
glow = )") +
         (glows ? "true" : "false") + R"(

[[object]]
name = "floor"
mesh = "plane"
size_x_m = 12.0
size_z_m = 12.0
casts_shadow = false
)";
}

// Mean colour change towards the glow colour of pixels at a given distance band (in pixels)
// from the sphere's silhouette, outside it.
double mean_change(const InkedFrame& with, const InkedFrame& without, const Mask& sphere,
                   int from_px, int to_px) {
  const Mask inner = sphere.dilated(from_px), outer = sphere.dilated(to_px);
  double sum = 0.0;
  size_t count = 0;
  for (size_t i = 0; i < sphere.bits.size(); ++i) {
    if (!outer.bits[i] || inner.bits[i]) continue;
    for (int c = 0; c < 3; ++c)
      sum += std::abs(int(with.rgba[i * 4 + c]) - int(without.rgba[i * 4 + c]));
    ++count;
  }
  return count == 0 ? 0.0 : sum / double(count);
}

TEST(Glow, HaloRoundGlowingObjectsFadesWithDistance) {
  app::Exhibit exhibit = open_test_exhibit(write_temp_scene(glow_scene(true)), kWidth, kHeight);
  const InkedFrame plain = read_frame(exhibit);
  apply(exhibit, {"glow.enabled=true"});
  frame::PassesRun ran = exhibit.renderer->render(exhibit.controls);
  EXPECT_FALSE(ran.gbuffer || ran.visibility) << "the glow control re-inks only";
  const InkedFrame glowing = read_frame(exhibit);
  ASSERT_TRUE(gl_clean());

  Mask sphere{kWidth, kHeight, std::vector<unsigned char>(size_t(kWidth) * kHeight, 0)};
  for (size_t i = 0; i < sphere.bits.size(); ++i) sphere.bits[i] = plain.object_ids[i] == kSphereId;
  ASSERT_GT(sphere.count(), 1000u);
  const double near = mean_change(glowing, plain, sphere, 1, 4);
  const double middle = mean_change(glowing, plain, sphere, 8, 12);
  const double far = mean_change(glowing, plain, sphere, 40, 60);
  std::printf("glow: mean |RGB change| 1-4 px out %.1f, 8-12 px %.1f, 40-60 px %.2f (of 255)\n",
              near, middle, far);
  EXPECT_GT(near, 10.0);
  EXPECT_GT(near, 1.5 * middle);
  EXPECT_GT(middle, 1.0);
  EXPECT_LT(far, 0.5);
  // Tinted towards the glow colour: on paper next to the sphere, blue drops most.
  const glm::vec3 glow = exhibit.renderer->style().glow_srgb;
  ASSERT_LT(glow.b, glow.r);
  const Mask ring = sphere.dilated(3);
  double red = 0.0, blue = 0.0;
  for (size_t i = 0; i < ring.bits.size(); ++i) {
    if (!ring.bits[i] || sphere.bits[i]) continue;
    red += int(glowing.rgba[i * 4]) - int(plain.rgba[i * 4]);
    blue += int(glowing.rgba[i * 4 + 2]) - int(plain.rgba[i * 4 + 2]);
  }
  EXPECT_GT(red, blue);
}

TEST(Glow, NothingGlowsWithoutGlowingObjects) {
  app::Exhibit exhibit = open_test_exhibit(write_temp_scene(glow_scene(false)), kWidth, kHeight);
  const InkedFrame plain = read_frame(exhibit);
  apply(exhibit, {"glow.enabled=true"});
  EXPECT_EQ(read_frame(exhibit).rgba, plain.rgba);
}

}  // namespace
}  // namespace hatchlight::testing
