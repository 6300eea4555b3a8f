// Pictures from PNG files (issue 14, part 6), 320x180: a billboard whose sprite is a ring (its
// alpha) is cut to the ring in the G-buffer and casts a ring's shadow through the shadow map,
// matching the exact reference, which cuts the same texels; and a projector whose gobo is a
// checker (its luminance) lights the floor in that checker. The PNGs are written here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "image/image_files.h"
#include "look_test_support.h"
#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "scene/picture_file.h"
#include "scene/projector.h"

namespace hatchlight::testing {
namespace {

constexpr int kPicturePx = 64;
constexpr int kSpriteId = 1, kFloorId = 2;  // scene order + 1

// An RGBA PNG in the temp folder: grey `level` and `alpha` at uv (v up).
template <class Level, class Alpha>
std::string write_picture(const std::string& name, Level level, Alpha alpha) {
  std::vector<std::uint8_t> rgba(std::size_t(kPicturePx) * kPicturePx * 4);
  for (int y = 0; y < kPicturePx; ++y) {
    for (int x = 0; x < kPicturePx; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / kPicturePx, (float(y) + 0.5f) / kPicturePx);
      std::uint8_t* texel = &rgba[(std::size_t(y) * kPicturePx + std::size_t(x)) * 4];
      texel[0] = texel[1] = texel[2] = level(uv);
      texel[3] = alpha(uv);
    }
  }
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hatchlight-picture-" + std::to_string(::getpid()) + "-" + name))
                               .string();
  image::write_file_atomically(path, image::encode_png_rgba(rgba, kPicturePx, kPicturePx));
  return path;
}

std::string ring_png() {
  return write_picture(
      "ring.png", [](glm::vec2) { return 0; },
      [](glm::vec2 uv) {
        const float r = glm::length(uv - glm::vec2(0.5f));
        return r > 0.22f && r < 0.46f ? 255 : 0;
      });
}

std::string billboard_scene(const std::string& sprite) {
  return R"(
[camera]
eye_m = [0.0, 4.0, 5.5]
target_m = [0.0, 0.9, 0.0]
fov_y_deg = 40.0

[controls]
"light.azimuth" = 135.0
"light.elevation" = 30.0
"light.distance" = 8.0
"light.radius" = 0.0
"technique" = "map"
"outline.enabled" = false

[[object]]
name = "ring"
mesh = "billboard"
facing = "axis"
width_m = 1.8
height_m = 1.8
translate_m = [0.0, 0.3, 0.0]
sprite = ")" +
         sprite +
         R"("
receives_shadow = false

[[object]]
name = "floor"
mesh = "plane"
size_x_m = 12.0
size_z_m = 12.0
casts_shadow = false
)";
}

struct SpriteShadow {
  std::size_t sprite_px = 0, floor_px = 0, shadowed_exact = 0, shadowed_rendered = 0, differ = 0;
};

SpriteShadow measure(const std::string& sprite) {
  const std::string scene = write_temp_scene(billboard_scene(sprite));
  app::Exhibit exhibit = open_test_exhibit(scene, kWidth, kHeight);
  exhibit.renderer->render(exhibit.controls);
  const std::vector<int> ids = exhibit.renderer->read_object_ids();
  const std::vector<float> rendered = exhibit.renderer->read_visibility();
  EXPECT_TRUE(gl_clean());
  const reference::SceneView view = reference::open_scene_view(
      {.scene = scene, .set = {}, .width_px = kWidth, .height_px = kHeight});
  const std::vector<float> exact =
      reference::render_visibility(view.scene, view.camera, view.light, {});
  SpriteShadow out;
  for (std::size_t p = 0; p < exact.size(); ++p) {
    out.sprite_px += ids[p] == kSpriteId;
    if (ids[p] != kFloorId || exact[p] < 0.0f || rendered[p] < 0.0f) continue;
    ++out.floor_px;
    out.shadowed_exact += exact[p] < 0.5f;
    out.shadowed_rendered += rendered[p] < 0.5f;
    out.differ += (rendered[p] < 0.5f) != (exact[p] < 0.5f);
  }
  return out;
}

TEST(PictureFiles, ARingSpriteCastsARingShadowAsTheReferenceDoes) {
  const SpriteShadow card = measure("card");
  const SpriteShadow ring = measure(ring_png());
  std::printf(
      "sprite px card/ring %zu/%zu; floor shadow card %zu exact %zu, ring %zu exact %zu; ring "
      "mismatch %zu of %zu floor px\n",
      card.sprite_px, ring.sprite_px, card.shadowed_rendered, card.shadowed_exact,
      ring.shadowed_rendered, ring.shadowed_exact, ring.differ, ring.floor_px);
  ASSERT_GT(card.sprite_px, 2000u);
  ASSERT_GT(card.shadowed_exact, 1000u);
  // The ring is about (0.46^2 - 0.22^2) * pi = 51 % of the quad.
  EXPECT_LT(ring.sprite_px, 0.7 * double(card.sprite_px));
  EXPECT_GT(ring.sprite_px, 0.35 * double(card.sprite_px));
  // Its shadow has a hole, in the picture and in the exact reference ...
  EXPECT_LT(ring.shadowed_rendered, 0.75 * double(card.shadowed_rendered));
  EXPECT_LT(ring.shadowed_exact, 0.75 * double(card.shadowed_exact));
  EXPECT_GT(ring.shadowed_exact, 0.25 * double(card.shadowed_exact));
  // ... the same hole: few floor pixels on the other side of 0.5.
  EXPECT_LT(double(ring.differ), 0.03 * double(ring.floor_px));
}

TEST(PictureFiles, AGoboPictureLightsItsPattern) {
  // A 4 x 4 checker: white squares are clear glass.
  const std::string checker = write_picture(
      "checker.png",
      [](glm::vec2 uv) { return (int(uv.x * 4.0f) + int(uv.y * 4.0f)) % 2 == 0 ? 255 : 0; },
      [](glm::vec2) { return 255; });
  auto scene_text = [&](bool with_projector) {
    return std::string(R"(
[camera]
eye_m = [0.0, 6.0, 6.0]
target_m = [0.0, 0.0, 0.0]
fov_y_deg = 45.0

[controls]
"light.elevation" = 30.0
"outline.enabled" = false
)") +
           (with_projector
                ? "\n[projector]\nposition_m = [0.0, 4.0, 0.0]\ntarget_m = [0.0, 0.0, 0.0]\n"
                  "up = [0.0, 0.0, -1.0]\nfov_y_deg = 50.0\nintensity = 0.6\ngobo = \"" +
                      checker + "\"\n"
                : std::string()) +
           R"(
[[object]]
name = "floor"
mesh = "plane"
size_x_m = 12.0
size_z_m = 12.0
casts_shadow = false
)";
  };
  app::Exhibit with = open_test_exhibit(write_temp_scene(scene_text(true)), kWidth, kHeight);
  with.renderer->render(with.controls);
  const std::vector<float> lit = with.renderer->read_tone_target(with.controls);
  app::Exhibit without = open_test_exhibit(write_temp_scene(scene_text(false)), kWidth, kHeight);
  without.renderer->render(without.controls);
  const std::vector<float> plain = without.renderer->read_tone_target(without.controls);
  ASSERT_TRUE(gl_clean());
  const scene::Projector& projector = *with.renderer->scene().projector;
  ASSERT_TRUE(projector.gobo_picture);
  const scene::Scene& scene = with.renderer->scene();
  const glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(kWidth) / float(kHeight)) * scene.camera.view());
  double glass_gain = 0.0, dark_gain = 0.0;
  std::size_t glass = 0, dark = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t p = std::size_t(y) * kWidth + std::size_t(x);
      if (lit[p] < 0.0f || plain[p] < 0.0f) continue;
      // The floor (y = 0) under this pixel's centre.
      const glm::vec2 ndc((float(x) + 0.5f) / kWidth * 2.0f - 1.0f,
                          (float(y) + 0.5f) / kHeight * 2.0f - 1.0f);
      const glm::vec4 near = inverse * glm::vec4(ndc, -1.0f, 1.0f),
                      far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
      const glm::vec3 origin = glm::vec3(near) / near.w;
      const glm::vec3 direction = glm::vec3(far) / far.w - origin;
      if (direction.y >= 0.0f) continue;
      const std::optional<glm::vec2> uv =
          scene::projector_uv(projector, origin + direction * (-origin.y / direction.y));
      if (!uv) continue;
      // Well inside a square: 0.05 of a slide from any edge of the checker.
      const glm::vec2 cell = glm::fract(*uv * 4.0f);
      if (glm::any(glm::lessThan(cell, glm::vec2(0.2f))) ||
          glm::any(glm::greaterThan(cell, glm::vec2(0.8f)))) {
        continue;
      }
      const double gain = double(lit[p]) - double(plain[p]);
      if (scene::picture_covers(*projector.gobo_picture, *uv)) {  // >= 128: clear
        glass_gain += gain;
        ++glass;
      } else {
        dark_gain += std::abs(gain);
        ++dark;
      }
    }
  }
  ASSERT_GT(glass, 300u);
  ASSERT_GT(dark, 300u);
  std::printf("gobo tone gain: clear %.3f (%zu px), dark %.4f (%zu px)\n", glass_gain / glass,
              glass, dark_gain / dark, dark);
  EXPECT_GT(glass_gain / glass, 0.15) << "the clear squares lighten the floor";
  EXPECT_LT(dark_gain / dark, 0.01) << "the dark squares leave it";
}

}  // namespace
}  // namespace hatchlight::testing
