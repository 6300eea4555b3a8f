// Light types of the shadow-map techniques against the exact reference (render/reference):
// a point light among its casters (a depth cube map: one map would miss shadows on some
// sides) and a spot light (a perspective map fitted to its cone; nothing lit outside it).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "render_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 360;

std::string scene_path(const char* name) {
  return std::string(HATCHLIGHT_SOURCE_DIR) + "/config/scenes/analytic/" + name + ".toml";
}

// The share of receiver pixels whose rendered visibility is on the other side of 0.5 from
// the exact one, and how many the reference has in shadow.
struct HardError {
  double mismatch = 0.0;
  size_t shadowed = 0;
};

HardError hard_error(const char* scene, const std::string& technique) {
  const std::vector<std::string> set = {"technique=" + technique};
  app::Exhibit exhibit = open_test_exhibit(scene_path(scene), kWidth, kHeight, set);
  exhibit.renderer->render(exhibit.controls);
  const std::vector<float> rendered = exhibit.renderer->read_visibility();
  const reference::SceneView view = reference::open_scene_view(
      {.scene = scene_path(scene), .set = set, .width_px = kWidth, .height_px = kHeight});
  const std::vector<float> exact =
      reference::render_visibility(view.scene, view.camera, view.light, {});
  HardError error;
  size_t compared = 0, differ = 0;
  for (size_t p = 0; p < exact.size(); ++p) {
    if (exact[p] < 0.0f || rendered[p] < 0.0f) continue;
    ++compared;
    error.shadowed += exact[p] < 0.5f;
    differ += (rendered[p] < 0.5f) != (exact[p] < 0.5f);
  }
  EXPECT_GT(compared, size_t(kWidth * kHeight / 4));
  error.mismatch = double(differ) / double(compared);
  std::printf("%s, %s: %zu px shadowed in the reference, %.3f %% mismatched\n", scene,
              technique.c_str(), error.shadowed, 100.0 * error.mismatch);
  return error;
}

TEST(PointLightAmongCasters, CubeMapCastsEveryShadow) {
  for (const char* technique : {"map", "pcf"}) {
    const HardError error = hard_error("light_among_casters", technique);
    EXPECT_GT(error.shadowed, 4000u) << "the four spheres' shadows are in view";
    EXPECT_LT(error.mismatch, 0.01) << technique;
  }
}

TEST(SpotLight, ShadowsMatchTheReference) {
  for (const char* technique : {"map", "pcf"}) {
    const HardError error = hard_error("spot_over_plane", technique);
    EXPECT_GT(error.shadowed, 2000u);
    EXPECT_LT(error.mismatch, 0.01) << technique;
  }
}

// Mean brightness (0..255) of a square of the output, rows bottom to top.
double mean_brightness(const std::vector<uint8_t>& rgba, int x0, int y0, int size) {
  double sum = 0.0;
  for (int y = y0; y < y0 + size; ++y) {
    for (int x = x0; x < x0 + size; ++x) sum += rgba[(size_t(y) * kWidth + size_t(x)) * 4 + 1];
  }
  return sum / double(size * size);
}

TEST(SpotLight, NothingIsLitOutsideTheCone) {
  app::Exhibit exhibit = open_test_exhibit(scene_path("spot_over_plane"), kWidth, kHeight);
  exhibit.renderer->render(exhibit.controls);
  const std::vector<uint8_t> rgba = exhibit.renderer->read_output_rgba();
  // The floor's corners lie outside the 40° cone; the floor near the bottom centre inside it.
  const double outside = mean_brightness(rgba, 4, 4, 24);
  const double inside = mean_brightness(rgba, kWidth / 2 + 40, 40, 24);
  std::printf("floor brightness outside the cone %.0f, inside %.0f\n", outside, inside);
  EXPECT_LT(outside, 0.6 * inside);
}

}  // namespace
}  // namespace hatchlight::testing
