// The slide projector (scene/projector.h): its slide lands where projective texture
// coordinates say, and nothing is projected backwards. The hard case
// config/scenes/hard/projector_behind_receiver.toml puts floor behind the projector in view.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "look_test_support.h"
#include "scene/gobo.h"
#include "scene/projector.h"

namespace hatchlight::testing {
namespace {

// Where the camera ray through pixel (x, y)'s centre meets the floor y = 0, or none above the
// horizon; `sphere_radius_m` > 0: none where the ray meets that sphere first.
std::optional<glm::vec3> floor_point(const scene::Scene& scene, int x, int y,
                                     const glm::vec3& sphere_centre_m, float sphere_radius_m) {
  const glm::mat4 inverse =
      glm::inverse(scene.camera.projection(float(kWidth) / float(kHeight)) * scene.camera.view());
  const glm::vec2 ndc((float(x) + 0.5f) / kWidth * 2.0f - 1.0f,
                      (float(y) + 0.5f) / kHeight * 2.0f - 1.0f);
  glm::vec4 near = inverse * glm::vec4(ndc, -1.0f, 1.0f),
            far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 origin = glm::vec3(near) / near.w;
  const glm::vec3 direction = glm::normalize(glm::vec3(far) / far.w - origin);
  if (sphere_radius_m > 0.0f) {
    const glm::vec3 to_centre = sphere_centre_m - origin;
    const float along = glm::dot(to_centre, direction);
    if (glm::dot(to_centre, to_centre) - along * along <= sphere_radius_m * sphere_radius_m)
      return std::nullopt;
  }
  if (direction.y >= -1e-6f) return std::nullopt;
  return origin + direction * (-origin.y / direction.y);
}

TEST(Projector, SlideLandsWhereProjectiveCoordinatesSay) {
  // Straight down onto a floor, camera above at an angle.
  const std::string scene_text = R"(
[camera]
eye_m = [0.0, 6.0, 5.0]
target_m = [0.0, 0.0, 0.0]
fov_y_deg = 45.0

[controls]
"light.elevation" = 30.0
"outline.enabled" = false

[projector]
position_m = [0.0, 4.0, 0.0]
target_m = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
fov_y_deg = 50.0
gobo = "window"
intensity = 0.6

[[object]]
name = "floor"
mesh = "plane"
size_x_m = 12.0
size_z_m = 12.0
casts_shadow = false
)";
  app::Exhibit with = open_test_exhibit(write_temp_scene(scene_text), kWidth, kHeight);
  with.renderer->render(with.controls);
  const std::vector<float> lit = with.renderer->read_tone_target(with.controls);
  app::Exhibit without =
      open_test_exhibit(write_temp_scene(without_table(scene_text, "projector")), kWidth, kHeight);
  without.renderer->render(without.controls);
  const std::vector<float> plain = without.renderer->read_tone_target(without.controls);
  ASSERT_TRUE(gl_clean());

  const scene::Projector& projector = *with.renderer->scene().projector;
  const std::vector<uint8_t> slide = scene::gobo_image(projector.gobo);
  // Slide texels well inside a pane or a bar (a 3-texel margin from any change).
  auto slide_at = [&](glm::vec2 uv) -> int {
    const int n = scene::kGoboSizeTexels;
    const int cx = int(uv.x * n), cy = int(uv.y * n);
    int value = -1;
    for (int dy = -3; dy <= 3; ++dy) {
      for (int dx = -3; dx <= 3; ++dx) {
        const int x = std::clamp(cx + dx, 0, n - 1), y = std::clamp(cy + dy, 0, n - 1);
        const int here = slide[size_t(y) * n + size_t(x)];
        if (value >= 0 && here != value) return -1;
        value = here;
      }
    }
    return value;
  };
  double glass_gain = 0.0, bar_gain = 0.0, outside_gain = 0.0;
  size_t glass = 0, bar = 0, outside = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const size_t p = size_t(y) * kWidth + size_t(x);
      if (lit[p] < 0.0f) continue;
      std::optional<glm::vec3> point = floor_point(with.renderer->scene(), x, y, {}, 0.0f);
      if (!point) continue;
      const double gain = double(lit[p]) - double(plain[p]);
      std::optional<glm::vec2> uv = scene::projector_uv(projector, *point);
      const int value = uv ? slide_at(*uv) : 0;
      if (!uv) {
        outside_gain += std::abs(gain);
        ++outside;
      } else if (value == 255) {
        glass_gain += gain;
        ++glass;
      } else if (value == 0) {
        bar_gain += std::abs(gain);
        ++bar;
      }
    }
  }
  ASSERT_GT(glass, 500u);
  ASSERT_GT(bar, 100u);
  ASSERT_GT(outside, 500u);
  std::printf(
      "projector tone gain: glass %.3f (%zu px), bars %.4f (%zu px), outside %.4f (%zu px)\n",
      glass_gain / glass, glass, bar_gain / bar, bar, outside_gain / outside, outside);
  EXPECT_GT(glass_gain / glass, 0.15) << "the clear panes lighten the floor";
  EXPECT_LT(bar_gain / bar, 0.01) << "the bars leave it";
  EXPECT_LT(outside_gain / outside, 1e-4) << "nothing outside the frustum";
}

TEST(Projector, HardCaseBehindTheReceiverProjectsNothingBackwards) {
  const std::string path = scene::resolve_scene_path("hard/projector_behind_receiver");
  app::Exhibit with = open_test_exhibit(path, kWidth, kHeight);
  const InkedFrame frame = read_frame(with);
  const std::vector<float> lit = with.renderer->read_tone_target(with.controls);
  app::Exhibit without = open_test_exhibit(
      write_temp_scene(without_table(read_text_file(path), "projector")), kWidth, kHeight);
  without.renderer->render(without.controls);
  const std::vector<float> plain = without.renderer->read_tone_target(without.controls);
  ASSERT_TRUE(gl_clean()) << "GL errors";
  for (size_t i = 0; i < lit.size(); ++i) {
    ASSERT_TRUE(std::isfinite(lit[i]) && std::isfinite(frame.visibility[i])) << "pixel " << i;
  }

  const scene::Projector& projector = *with.renderer->scene().projector;
  const glm::vec3 aim = glm::normalize(projector.target_m - projector.position_m);
  size_t behind = 0, behind_lit = 0, lit_pixels = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const size_t p = size_t(y) * kWidth + size_t(x);
      if (lit[p] < 0.0f) continue;
      const bool changed = std::abs(lit[p] - plain[p]) > 1e-4f;
      lit_pixels += changed;
      // The sphere (as in the scene file, with a margin) hides the floor it covers.
      std::optional<glm::vec3> point =
          floor_point(with.renderer->scene(), x, y, {0.0f, 1.0f, 0.0f}, 0.85f);
      if (!point || glm::dot(*point - projector.position_m, aim) > -0.05f) continue;
      ++behind;
      behind_lit += changed;
    }
  }
  std::printf("floor behind the projector: %zu px, %zu lit; lit in front: %zu px\n", behind,
              behind_lit, lit_pixels);
  ASSERT_GT(behind, 1000u) << "the floor behind the projector should be in view";
  EXPECT_EQ(behind_lit, 0u) << "the slide is projected backwards";
  EXPECT_GT(lit_pixels, 500u) << "the projector lights the floor in front of it";
}

}  // namespace
}  // namespace hatchlight::testing
