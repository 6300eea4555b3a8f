// Billboards (scene/billboard.h): alpha-tested sprites, hatched like the rest, casting their
// shape's shadow through the shadow map; and the hard case of a camera looking straight down
// an axis billboard's up axis: finite buffers, no GL errors, a shadow, the same picture every
// time.
#include <gtest/gtest.h>

#include <cmath>

#include "look_test_support.h"
#include "shadows/light_depth_map.h"
#include "view/gpu_scene.h"

namespace hatchlight::testing {
namespace {

constexpr int kTreeId = 1, kFigureId = 2, kFloorId = 3;  // scene order + 1

// A tree (axis) and a figure (screen) on a floor, lit from the side; `sprite` for both.
std::string sprite_scene(const std::string& sprite) {
  return R"(
[camera]
eye_m = [0.0, 2.5, 7.0]
target_m = [0.0, 1.0, 0.0]
fov_y_deg = 40.0

[controls]
"light.azimuth" = 60.0
"light.elevation" = 35.0
"light.distance" = 8.0
"technique" = "map"
"outline.enabled" = false

[[object]]
name = "tree"
mesh = "billboard"
facing = "axis"
width_m = 1.6
height_m = 2.4
sprite = ")" +
         sprite + R"("
receives_shadow = false

[[object]]
name = "figure"
mesh = "billboard"
facing = "screen"
width_m = 0.6
height_m = 1.2
translate_m = [-1.8, 0.0, 0.5]
sprite = ")" +
         sprite + R"("
receives_shadow = false

[[object]]
name = "floor"
mesh = "plane"
size_x_m = 12.0
size_z_m = 12.0
casts_shadow = false
)";
}

struct SpriteFrame {
  size_t tree_pixels = 0, figure_pixels = 0, shadow_pixels = 0;
  double tree_tone = 0.0, tree_contrast = 0.0;
};

SpriteFrame render_sprites(const std::string& sprite) {
  app::Exhibit exhibit = open_test_exhibit(write_temp_scene(sprite_scene(sprite)), kWidth, kHeight);
  const InkedFrame frame = read_frame(exhibit);
  EXPECT_TRUE(gl_clean());
  SpriteFrame out;
  // Neighbours along x and along y: strokes differ from their neighbours across them,
  // whichever way they run (long strokes along x differ little along x).
  size_t pairs[2] = {0, 0};
  double contrast[2] = {0.0, 0.0};
  const size_t row = size_t(kWidth);
  for (size_t i = 0; i + 1 < frame.object_ids.size(); ++i) {
    const int id = frame.object_ids[i];
    out.figure_pixels += id == kFigureId;
    out.shadow_pixels += id == kFloorId && frame.visibility[i] < 0.5f;
    if (id != kTreeId) continue;
    ++out.tree_pixels;
    out.tree_tone += frame.tone[i];
    const size_t neighbours[2] = {i + 1, i + row};
    for (int axis = 0; axis < 2; ++axis) {
      const size_t j = neighbours[axis];
      if (j < frame.object_ids.size() && frame.object_ids[j] == kTreeId) {
        contrast[axis] += std::abs(frame.tone[j] - frame.tone[i]);
        ++pairs[axis];
      }
    }
  }
  out.tree_tone /= double(std::max<size_t>(out.tree_pixels, 1));
  for (int axis = 0; axis < 2; ++axis)
    out.tree_contrast =
        std::max(out.tree_contrast, contrast[axis] / double(std::max<size_t>(pairs[axis], 1)));
  return out;
}

TEST(Billboards, SpritesAreAlphaTestedHatchedAndShadowThroughTheirAlpha) {
  const SpriteFrame card = render_sprites("card");
  const SpriteFrame tree = render_sprites("tree");
  const SpriteFrame figure = render_sprites("figure");
  std::printf(
      "pixels card/tree-or-figure sprite: tree %zu/%zu, figure %zu/%zu, floor shadow %zu/%zu\n",
      card.tree_pixels, tree.tree_pixels, card.figure_pixels, figure.figure_pixels,
      card.shadow_pixels, tree.shadow_pixels);
  std::printf("tree sprite: mean tone %.3f, neighbour contrast %.3f\n", tree.tree_tone,
              tree.tree_contrast);
  ASSERT_GT(card.tree_pixels, 1000u);
  ASSERT_GT(card.figure_pixels, 200u);
  // The sprite's transparent texels are not drawn: fewer pixels than the whole quad.
  EXPECT_LT(tree.tree_pixels, 0.85 * double(card.tree_pixels));
  EXPECT_GT(tree.tree_pixels, 0.3 * double(card.tree_pixels));
  EXPECT_LT(figure.figure_pixels, 0.8 * double(card.figure_pixels));
  EXPECT_GT(figure.figure_pixels, 0.2 * double(card.figure_pixels));
  // ... and cast no shadow: the shadow has the sprites' shape, not the quads'.
  ASSERT_GT(card.shadow_pixels, 500u);
  EXPECT_LT(tree.shadow_pixels, 0.85 * double(card.shadow_pixels));
  EXPECT_GT(tree.shadow_pixels, 0.2 * double(card.shadow_pixels));
  // Hatched like the rest: strokes (neighbours differ), neither blank nor solid.
  EXPECT_GT(tree.tree_contrast, 0.04);
  EXPECT_GT(tree.tree_tone, 0.1);
  EXPECT_LT(tree.tree_tone, 0.95);
}

// Draws a light depth map of `scene`'s casters (a map of its own, beside the renderer's) and
// says whether it compiled the billboards' alpha-test variant for them.
bool depth_map_compiles_sprites(const scene::Scene& scene) {
  const view::GpuScene gpu_scene(scene);
  view::FrameView view;
  view.gpu_scene = &gpu_scene;
  shadows::LightDepthMap map;
  map.render(view, shadows::LightFrustum{}, 64);
  EXPECT_TRUE(gl_clean()) << "GL errors";
  return map.sprites_compiled();
}

TEST(Billboards, LightDepthMapCompilesTheAlphaTestOnlyForBillboards) {
  const app::Exhibit exhibit = open_test_exhibit(write_temp_scene(sprite_scene("tree")), 64, 36);
  scene::Scene without_sprites = exhibit.renderer->scene();
  std::erase_if(without_sprites.objects, [](const scene::SceneObject& object) {
    return object.sprite != scene::Sprite::None;
  });
  ASSERT_EQ(without_sprites.objects.size(), 1u) << "the floor is left";
  without_sprites.objects[0].casts_shadow = true;  // so the map draws an opaque caster
  EXPECT_FALSE(depth_map_compiles_sprites(without_sprites));
  EXPECT_TRUE(depth_map_compiles_sprites(exhibit.renderer->scene()));
}

TEST(Billboards, HardCaseCameraDownTheUpAxisIsFiniteAndStable) {
  auto render = [] {
    app::Exhibit exhibit = open_test_exhibit("hard/billboard_along_up_axis", kWidth, kHeight);
    for (const scene::SceneObject& object : exhibit.renderer->scene().objects) {
      for (const scene::Vertex& v : object.mesh.vertices) {
        EXPECT_TRUE(std::isfinite(v.position_m.x + v.position_m.y + v.position_m.z + v.normal.x +
                                  v.normal.y + v.normal.z))
            << object.name;
      }
    }
    InkedFrame frame = read_frame(exhibit);
    const std::vector<float> tone = exhibit.renderer->read_tone_target(exhibit.controls);
    EXPECT_TRUE(gl_clean()) << "GL errors";
    for (size_t i = 0; i < tone.size(); ++i) {
      EXPECT_TRUE(std::isfinite(tone[i]) && std::isfinite(frame.visibility[i])) << "pixel " << i;
      if (!std::isfinite(tone[i])) break;
    }
    return frame;
  };
  const InkedFrame first = render();
  size_t shadow = 0, figure = 0;
  for (size_t i = 0; i < first.object_ids.size(); ++i) {
    shadow += first.object_ids[i] == kFloorId && first.visibility[i] < 0.5f;
    figure += first.object_ids[i] == kFigureId;
  }
  std::printf(
      "seen from straight above: %zu floor pixels in shadow, the screen-facing figure %zu px\n",
      shadow, figure);
  EXPECT_GT(shadow, 300u) << "the edge-on tree still casts its shadow";
  EXPECT_GT(figure, 50u) << "the screen billboard faces the camera";
  EXPECT_EQ(first.rgba, render().rgba) << "the same picture every time";
}

}  // namespace
}  // namespace hatchlight::testing
