// The default exhibit rendered headless: it is hatched, and the visibility the ink was
// shaded with has the knot's shadow on the disc exactly where a projection from the light
// says it falls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "render_test_support.h"
#include "scene/scene_controls.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 360;

struct RenderedExhibit {
  app::Exhibit exhibit;
  std::vector<float> visibility;
  std::vector<uint8_t> rgba;
};

RenderedExhibit render_default(const std::vector<std::string>& set = {}) {
  RenderedExhibit out{open_test_exhibit("default", kWidth, kHeight, set), {}, {}};
  out.exhibit.renderer->render(out.exhibit.controls);
  out.visibility = out.exhibit.renderer->read_visibility();
  out.rgba = out.exhibit.renderer->read_output_rgba();
  return out;
}

float luminance(const std::vector<uint8_t>& rgba, size_t pixel) {
  return (0.2126f * rgba[pixel * 4] + 0.7152f * rgba[pixel * 4 + 1] +
          0.0722f * rgba[pixel * 4 + 2]) /
         255.0f;
}

glm::mat4 camera_view_projection(const scene::Scene& scene) {
  return scene.camera.projection(float(kWidth) / float(kHeight)) * scene.camera.view();
}

// Screen pixels covered by `object` seen from the camera.
Mask object_on_screen(const scene::SceneObject& object, const glm::mat4& view_projection) {
  Mask mask{kWidth, kHeight, std::vector<unsigned char>(size_t(kWidth) * kHeight, 0)};
  const auto& vertices = object.mesh.vertices;
  const auto& indices = object.mesh.indices;
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    glm::vec2 window[3];
    bool visible = true;
    for (int k = 0; k < 3; ++k) {
      glm::vec3 world = glm::vec3(object.model * glm::vec4(vertices[indices[i + k]].position_m, 1));
      visible = visible && to_window(view_projection, world, kWidth, kHeight, window[k]);
    }
    if (visible) rasterise_triangle(mask, window[0], window[1], window[2]);
  }
  return mask;
}

// The casters' shadow on the plane y = 0 from a point light, in screen pixels.
Mask analytic_shadow_on_floor(const scene::Scene& scene, const glm::vec3& light_m,
                              const glm::mat4& view_projection) {
  Mask mask{kWidth, kHeight, std::vector<unsigned char>(size_t(kWidth) * kHeight, 0)};
  for (const scene::SceneObject& object : scene.objects) {
    if (!object.casts_shadow) continue;
    const auto& vertices = object.mesh.vertices;
    const auto& indices = object.mesh.indices;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
      glm::vec2 window[3];
      bool visible = true;
      for (int k = 0; k < 3; ++k) {
        glm::vec3 p = glm::vec3(object.model * glm::vec4(vertices[indices[i + k]].position_m, 1));
        glm::vec3 on_floor = light_m + (p - light_m) * (light_m.y / (light_m.y - p.y));
        visible = visible && to_window(view_projection, on_floor, kWidth, kHeight, window[k]);
      }
      if (visible) rasterise_triangle(mask, window[0], window[1], window[2]);
    }
  }
  return mask;
}

TEST(DefaultExhibit, IsHatchedNotBlankNotSolid) {
  RenderedExhibit rendered = render_default();
  // Over the surfaces: the mean tone lies between paper and solid ink, and neighbouring
  // pixels differ a lot (strokes and gaps), which a flat grey fill would not.
  size_t surface = 0, pairs = 0;
  double luminance_sum = 0.0, neighbour_difference = 0.0;
  for (int y = 0; y + 1 < kHeight; ++y) {
    for (int x = 0; x + 1 < kWidth; ++x) {
      size_t p = size_t(y) * kWidth + size_t(x);
      if (rendered.visibility[p] < 0.0f) continue;
      ++surface;
      luminance_sum += luminance(rendered.rgba, p);
      // Strokes run in many directions over the knot and disc: take the larger of the
      // horizontal and vertical neighbour differences.
      size_t right = p + 1, up = p + kWidth;
      if (rendered.visibility[right] >= 0.0f && rendered.visibility[up] >= 0.0f) {
        float here = luminance(rendered.rgba, p);
        neighbour_difference += std::max(std::abs(here - luminance(rendered.rgba, right)),
                                         std::abs(here - luminance(rendered.rgba, up)));
        ++pairs;
      }
    }
  }
  ASSERT_GT(surface, size_t(kWidth * kHeight / 5))
      << "the exhibit should fill a good part of the frame";
  double mean = luminance_sum / double(surface);
  double contrast = neighbour_difference / double(pairs);
  EXPECT_GT(mean, 0.35) << "surfaces are nearly solid ink";
  EXPECT_LT(mean, 0.92) << "surfaces are nearly blank paper";
  EXPECT_GT(contrast, 0.04) << "no strokes: neighbouring pixels barely differ (" << contrast << ")";
}

TEST(DefaultExhibit, KnotShadowFallsWhereTheLightProjectsIt) {
  RenderedExhibit rendered = render_default();
  const scene::Scene& scene = rendered.exhibit.renderer->scene();
  const control::ControlState& controls = rendered.exhibit.controls;
  scene::LightPose light = scene::light_pose(scene.light, float(controls.number("light.azimuth")),
                                             float(controls.number("light.elevation")),
                                             float(controls.number("light.distance")));
  glm::mat4 view_projection = camera_view_projection(scene);
  Mask shadow = analytic_shadow_on_floor(scene, light.position_m, view_projection);
  Mask knot{kWidth, kHeight, std::vector<unsigned char>(size_t(kWidth) * kHeight, 0)};
  for (const scene::SceneObject& object : scene.objects) {
    if (object.casts_shadow) {
      Mask covered = object_on_screen(object, view_projection);
      for (size_t i = 0; i < covered.bits.size(); ++i) knot.bits[i] |= covered.bits[i];
    }
  }
  // Only disc pixels not hidden by the knot, away from edges (filter width and bias).
  Mask knot_grown = knot.dilated(2);
  Mask inside = shadow.eroded(3);
  Mask near = shadow.dilated(3);
  size_t inside_total = 0, inside_dark = 0, outside_total = 0, outside_lit = 0;
  for (size_t p = 0; p < rendered.visibility.size(); ++p) {
    float v = rendered.visibility[p];
    if (v < 0.0f || knot_grown.bits[p]) continue;
    if (inside.bits[p]) {
      ++inside_total;
      inside_dark += v < 0.5f;
    } else if (!near.bits[p]) {
      ++outside_total;
      outside_lit += v > 0.5f;
    }
  }
  ASSERT_GT(inside_total, 500u) << "the knot's shadow should be visible on the disc";
  ASSERT_GT(outside_total, 5000u);
  EXPECT_GT(double(inside_dark) / double(inside_total), 0.97)
      << inside_dark << " of " << inside_total << " predicted-shadow pixels are shadowed";
  EXPECT_GT(double(outside_lit) / double(outside_total), 0.99)
      << outside_lit << " of " << outside_total << " predicted-lit pixels are lit";
}

TEST(DefaultExhibit, ShadowMovesWithTheLight) {
  RenderedExhibit before = render_default({"light.azimuth=35"});
  RenderedExhibit after = render_default({"light.azimuth=125"});
  size_t changed = 0, surface = 0;
  for (size_t p = 0; p < before.visibility.size(); ++p) {
    if (before.visibility[p] < 0.0f) continue;
    ++surface;
    changed += std::abs(before.visibility[p] - after.visibility[p]) > 0.5f;
  }
  EXPECT_GT(double(changed) / double(surface), 0.02);
}

TEST(DefaultExhibit, NothingIsDrawnWhenNothingChanged) {
  app::Exhibit exhibit = open_test_exhibit("default", kWidth, kHeight);
  frame::PassesRun first = exhibit.renderer->render(exhibit.controls);
  EXPECT_TRUE(first.gbuffer && first.visibility && first.shading);
  frame::PassesRun idle = exhibit.renderer->render(exhibit.controls);
  EXPECT_FALSE(idle.gbuffer || idle.visibility || idle.shading);
  // Moving the light keeps the camera's G-buffer.
  control::ChangeSet changes = scene::apply_tokens(exhibit.controls, {"light.azimuth=90"}, "test");
  exhibit.renderer->invalidate(frame::passes_invalidated_by(changes));
  frame::PassesRun moved = exhibit.renderer->render(exhibit.controls);
  EXPECT_FALSE(moved.gbuffer);
  EXPECT_TRUE(moved.visibility && moved.shading);
}

}  // namespace
}  // namespace hatchlight::testing
