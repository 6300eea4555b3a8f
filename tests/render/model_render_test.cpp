// Model files drawn by the default technique (pcf): the shared real meshes spot.obj (closed) and
// teapot.obj (open), each on a floor in a scene written here (the repository holds no model
// files); skipped when ../shared/data/meshes is absent. The object must be drawn (its id covers
// pixels) and its shadow on the floor match the exact reference as the technique tests measure
// it (share of receiver pixels on the other side of 0.5).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "render_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kModelWidth = 320;
constexpr int kModelHeight = 180;
constexpr int kFloorId = 1, kModelId = 2;  // object i has id i + 1

class ModelRender : public ::testing::Test {
 protected:
  ScratchModelCache scratch_{"model-render"};
  const std::filesystem::path& folder_ = scratch_.folder();
  std::string scene_for(const std::string& model) {
    const std::string path = (folder_ / "model.toml").string();
    std::ofstream(path) << "[camera]\neye_m = [0.0, 1.3, 2.0]\ntarget_m = [0.0, 0.3, -0.3]\n"
                           "fov_y_deg = 40.0\n\n"
                           "[controls]\n\"light.azimuth\" = 40.0\n\"light.elevation\" = 40.0\n"
                           "\"light.distance\" = 5.0\n\"light.radius\" = 0.0\n\n"
                           "[[object]]\nname = \"floor\"\nmesh = \"plane\"\nsize_x_m = 4.0\n"
                           "size_z_m = 4.0\ncasts_shadow = false\n\n"
                           "[[object]]\nname = \"model\"\nmodel = \""
                        << model
                        << "\"\nfit_size_m = 1.0\nrest_on_floor = true\nreceives_shadow = false\n";
    return path;
  }
};

void expect_drawn_and_shadowed(const std::string& scene) {
  app::Exhibit exhibit = open_test_exhibit(scene, kModelWidth, kModelHeight);
  exhibit.renderer->render(exhibit.controls);
  const std::vector<int> ids = exhibit.renderer->read_object_ids();
  const std::vector<float> rendered = exhibit.renderer->read_visibility();
  std::size_t model_px = 0;
  for (int id : ids) model_px += id == kModelId;
  const reference::SceneView view = reference::open_scene_view(
      {.scene = scene, .set = {}, .width_px = kModelWidth, .height_px = kModelHeight});
  const std::vector<float> exact =
      reference::render_visibility(view.scene, view.camera, view.light, {});
  std::size_t compared = 0, differ = 0, shadowed = 0;
  for (std::size_t p = 0; p < exact.size(); ++p) {
    if (ids[p] != kFloorId || exact[p] < 0.0f || rendered[p] < 0.0f) continue;
    ++compared;
    shadowed += exact[p] < 0.5f;
    differ += (rendered[p] < 0.5f) != (exact[p] < 0.5f);
  }
  const double mismatch = compared > 0 ? double(differ) / double(compared) : 1.0;
  std::printf(
      "model covers %zu px; floor %zu px, %zu shadowed in the reference, %.3f %% mismatched\n",
      model_px, compared, shadowed, 100.0 * mismatch);
  EXPECT_GT(model_px, std::size_t(kModelWidth * kModelHeight / 20));
  EXPECT_GT(shadowed, 500u) << "the model's shadow is on the floor in view";
  EXPECT_LT(mismatch, 0.02);
}

TEST_F(ModelRender, SpotIsDrawnAndShadows) {
  const std::string spot = std::string(HATCHLIGHT_SOURCE_DIR) + "/../shared/data/meshes/spot.obj";
  if (!std::filesystem::exists(spot)) GTEST_SKIP() << "no " << spot << " (the shared test meshes)";
  expect_drawn_and_shadowed(scene_for(spot));
}

TEST_F(ModelRender, OpenTeapotIsDrawnAndShadows) {
  const std::string teapot =
      std::string(HATCHLIGHT_SOURCE_DIR) + "/../shared/data/meshes/teapot.obj";
  if (!std::filesystem::exists(teapot))
    GTEST_SKIP() << "no " << teapot << " (the shared test meshes)";
  expect_drawn_and_shadowed(scene_for(teapot));
}

}  // namespace
}  // namespace hatchlight::testing
