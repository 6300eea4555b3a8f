// Light from an environment probe (scene [environment], issue 19): its irradiance lightens
// the hatching on the window's side, in the tone target the ink is measured against and in the
// ink; at intensity 0, or from an all-black probe, the frame is exactly the one without it; a
// probe of one very bright texel (the hard case config/scenes/hard/environment_sun.toml)
// gives no NaN; irradiance_only = false hatches the probe as the backdrop and leaves the
// surfaces as they were.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "image/radiance_hdr.h"
#include "look_test_support.h"

namespace hatchlight::testing {
namespace {

// A sphere seen from +z (screen right is +x), lit from straight in front and above, so the
// scene light alone shades its two halves alike; the room probe's window is on +x.
std::string sphere_scene(const std::string& environment) {
  return R"(
[camera]
eye_m = [0.0, 0.0, 5.0]
target_m = [0.0, 0.0, 0.0]
fov_y_deg = 35.0

[controls]
"light.azimuth" = 0.0
"light.elevation" = 40.0
"light.distance" = 6.0
"outline.enabled" = false
"technique" = "map"

)" + environment +
         R"(
[[object]]
name = "sphere"
mesh = "sphere"
radius_m = 1.0
segments_around = 64
rings = 32
)";
}

std::string room_probe(const std::string& more = "") {
  return "[environment]\nprobe = \"" + std::string(HATCHLIGHT_SOURCE_DIR) +
         "/config/probes/window_east.png\"\n" + more;
}

struct Frame {
  std::vector<float> tone_target;  // -1 where no surface is
  InkedFrame ink;
};

Frame render(const std::string& scene_path) {
  app::Exhibit exhibit = open_test_exhibit(scene_path, kWidth, kHeight);
  Frame frame;
  frame.ink = read_frame(exhibit);
  frame.tone_target = exhibit.renderer->read_tone_target(exhibit.controls);
  EXPECT_TRUE(gl_clean()) << scene_path;
  return frame;
}

// Mean of `values` over the surface pixels right (+x) and left of the screen's centre column.
std::pair<double, double> halves(const std::vector<float>& values, const std::vector<int>& ids) {
  double right = 0.0, left = 0.0;
  size_t right_count = 0, left_count = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const size_t p = size_t(y) * kWidth + size_t(x);
      if (ids[p] == 0) continue;
      (x >= kWidth / 2 ? right : left) += values[p];
      ++(x >= kWidth / 2 ? right_count : left_count);
    }
  }
  EXPECT_GT(right_count, 2000u);
  EXPECT_GT(left_count, 2000u);
  return {right / double(right_count), left / double(left_count)};
}

TEST(Environment, WindowSideOfTheSphereIsLighter) {
  const Frame plain = render(write_temp_scene(sphere_scene("")));
  const Frame lit = render(write_temp_scene(sphere_scene(room_probe("intensity = 2.0\n"))));
  const auto [plain_right, plain_left] = halves(plain.tone_target, plain.ink.object_ids);
  const auto [lit_right, lit_left] = halves(lit.tone_target, lit.ink.object_ids);
  const auto [ink_right, ink_left] = halves(lit.ink.tone, lit.ink.object_ids);
  std::printf(
      "tone target, +x half / -x half: without the probe %.3f / %.3f, with it %.3f / %.3f; "
      "ink %.3f / %.3f\n",
      plain_right, plain_left, lit_right, lit_left, ink_right, ink_left);
  EXPECT_LT(std::abs(plain_right - plain_left), 0.01) << "the scene light alone is symmetric";
  EXPECT_GT(lit_right - lit_left, 0.05) << "the window side is lighter";
  EXPECT_GT(ink_right - ink_left, 0.03) << "in the ink too";
  EXPECT_GE(lit_left, plain_left - 1e-6) << "the probe only adds light";
}

TEST(Environment, IntensityZeroIsExactlyNoEnvironment) {
  const Frame plain = render(write_temp_scene(sphere_scene("")));
  const Frame off = render(write_temp_scene(sphere_scene(room_probe("intensity = 0.0\n"))));
  EXPECT_EQ(off.tone_target, plain.tone_target);
  EXPECT_EQ(off.ink.rgba, plain.ink.rgba);
}

TEST(Environment, HardCaseBlackProbeIsExactlyNoEnvironment) {
  const std::string path = scene::resolve_scene_path("hard/environment_black");
  const Frame black = render(path);
  const Frame plain = render(write_temp_scene(without_table(read_text_file(path), "environment")));
  EXPECT_EQ(black.tone_target, plain.tone_target);
  EXPECT_EQ(black.ink.rgba, plain.ink.rgba);
}

TEST(Environment, HardCaseSingleBrightTexelIsFiniteAndLightsItsSide) {
  if (!image::decodes_radiance_hdr()) GTEST_SKIP() << "this build reads no .hdr";
  const std::string path = scene::resolve_scene_path("hard/environment_sun");
  const Frame sun = render(path);
  const Frame plain = render(write_temp_scene(without_table(read_text_file(path), "environment")));
  size_t bad = 0, lighter = 0, darker = 0;
  for (size_t i = 0; i < sun.tone_target.size(); ++i) {
    const float t = sun.tone_target[i];
    bad += !(t == -1.0f || (t >= 0.0f && t <= 1.0f));
    lighter += t > plain.tone_target[i] + 1e-3f;
    darker += t < plain.tone_target[i] - 1e-6f;
  }
  std::printf("single bright texel: %zu px lighter than without it, %zu darker, %zu bad\n", lighter,
              darker, bad);
  EXPECT_EQ(bad, 0u) << "NaN or out of [0, 1]";
  EXPECT_EQ(darker, 0u) << "the ringing below zero must be clamped, not subtract light";
  EXPECT_GT(lighter, 2000u);
}

TEST(Environment, BackdropIsHatchedAndSurfacesStayAsTheyWere) {
  const Frame paper = render(write_temp_scene(sphere_scene(room_probe("intensity = 2.0\n"))));
  const Frame backdrop = render(write_temp_scene(
      sphere_scene(room_probe("intensity = 2.0\nirradiance_only = false\nrotate_deg = 90.0\n"))));
  const Frame turned =
      render(write_temp_scene(sphere_scene(room_probe("intensity = 2.0\nrotate_deg = 90.0\n"))));
  EXPECT_EQ(backdrop.tone_target, turned.tone_target) << "the backdrop touches no surface";
  size_t background = 0, inked = 0, surface_changed = 0, paper_inked = 0;
  for (size_t i = 0; i < backdrop.ink.object_ids.size(); ++i) {
    const bool surface = backdrop.ink.object_ids[i] != 0;
    const bool same = std::equal(&backdrop.ink.rgba[i * 4], &backdrop.ink.rgba[i * 4 + 4],
                                 &turned.ink.rgba[i * 4]);
    if (surface) {
      surface_changed += !same;
      continue;
    }
    ++background;
    inked += backdrop.ink.tone[i] < 0.95f;
    paper_inked += paper.ink.tone[i] < 0.99f;
  }
  EXPECT_EQ(paper_inked, 0u) << "irradiance_only: the background is paper";
  std::printf("backdrop: %zu of %zu background px inked\n", inked, background);
  EXPECT_EQ(surface_changed, 0u);
  // Turned by 90°, the window faces -z, behind the sphere: the walls around it are dim.
  EXPECT_GT(inked, background / 4);
}

}  // namespace
}  // namespace hatchlight::testing
