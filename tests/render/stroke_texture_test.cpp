// Issue 14: strokes read as pen lines and the tonal art map's tile does not show. On a flat,
// evenly lit plane seen square on (its hatch along the screen's x), 640x360:
//  - the ink's normalised autocorrelation at the tile's period on screen, along both tile
//    axes, is at most 0.2 (an exact repeat of the tile gives about 1);
//  - in the mid tones the median ink run along the hatch is at least 6 line spacings long.
// The figures are printed.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "ink_statistics.h"
#include "look_test_support.h"
#include "npr/ink_tone.h"
#include "npr/style.h"
#include "npr/tonal_art_map.h"
#include "scene/mesh.h"

namespace hatchlight::testing {
namespace {

constexpr int kFrameWidth = 640;
constexpr int kFrameHeight = 360;
constexpr double kMaxPeriodCorrelation = 0.2;
constexpr double kMinRunOverSpacing = 6.0;

// Seen from 5 m straight down, a unit of hatch coordinates (1 / 2.2 m at the default strokes
// per metre) is about 48 px across, as on the default exhibit's floor at 1280x720. Lit by a
// directional light only: the tone is 0.12 + 0.88 sin(elevation) everywhere.
std::string flat_plane_scene() {
  return R"(name = "flat plane"
[camera]
eye_m = [0.0, 5.0, 0.0]
target_m = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
fov_y_deg = 38.0
near_m = 0.5
far_m = 20.0

[light]
type = "directional"

[controls]
"light.azimuth" = 0.0

[[object]]
name = "floor"
mesh = "plane"
size_x_m = 14.0
size_z_m = 14.0
casts_shadow = false
receives_shadow = false
)";
}

double elevation_for_tone_deg(double tone, double ambient_tone) {
  return glm::degrees(std::asin((tone - ambient_tone) / (1.0 - ambient_tone)));
}

struct FlatFrame {
  InkImage ink;
  glm::vec2 tile_u_px;  // one tile of the light hatch along u, on screen
  glm::vec2 tile_v_px;  // ... along v
};

// One exhibit for every frame of the file (opening one makes every style's tonal art map).
app::Exhibit& flat_plane_exhibit() {
  static app::Exhibit exhibit = open_test_exhibit(write_temp_scene(flat_plane_scene()), kFrameWidth,
                                                  kFrameHeight, {"outline.enabled=false"});
  return exhibit;
}

FlatFrame render_flat_plane(double tone) {
  app::Exhibit& exhibit = flat_plane_exhibit();
  const npr::Style& style = exhibit.renderer->style();
  apply(exhibit,
        {"light.elevation=" + std::to_string(elevation_for_tone_deg(tone, style.ambient_tone))});
  frame::Renderer& renderer = *exhibit.renderer;
  renderer.render(exhibit.controls);
  const std::vector<float> rendered =
      npr::tone_of_rgba(renderer.read_output_rgba(), style.ink_srgb, style.paper_srgb);
  FlatFrame frame;
  frame.ink = {kFrameWidth, kFrameHeight, std::vector<float>(rendered.size())};
  for (std::size_t i = 0; i < rendered.size(); ++i) frame.ink.ink[i] = 1.0f - rendered[i];

  // The plane's hatch coordinates are (x, z) x strokes per metre x the style's density; the
  // ink style's light hatch is not rotated (u along x).
  EXPECT_EQ(style.light_hatch_angle_deg, 0.0f);
  const float tile_m = 1.0f / (scene::kDefaultStrokesPerM * style.hatch_density *
                               npr::tiles_per_hatch_unit(npr::tonal_art_map_params(style)));
  const scene::Camera& camera = renderer.scene().camera;
  const glm::mat4 view_projection =
      camera.projection(float(kFrameWidth) / float(kFrameHeight)) * camera.view();
  glm::vec2 origin, along_u, along_v;
  EXPECT_TRUE(to_window(view_projection, glm::vec3(0.0f), kFrameWidth, kFrameHeight, origin));
  EXPECT_TRUE(
      to_window(view_projection, glm::vec3(tile_m, 0, 0), kFrameWidth, kFrameHeight, along_u));
  EXPECT_TRUE(
      to_window(view_projection, glm::vec3(0, 0, tile_m), kFrameWidth, kFrameHeight, along_v));
  frame.tile_u_px = along_u - origin;
  frame.tile_v_px = along_v - origin;
  return frame;
}

TEST(StrokeTexture, TheTilesRepeatDoesNotShowOnAFlatPlane) {
  const FlatFrame frame = render_flat_plane(0.45);
  ASSERT_GT(glm::length(frame.tile_u_px), 20.0f) << "the tile should be strokes long on screen";
  const double along_u = peak_autocorrelation_near(frame.ink, frame.tile_u_px);
  const double along_v = peak_autocorrelation_near(frame.ink, frame.tile_v_px);
  // The measure can tell: a few pixels along a stroke the ink is still much like itself.
  const double along_stroke = normalised_autocorrelation(frame.ink, 3, 0);
  std::printf(
      "flat plane %dx%d, tone 0.45: tile (%.1f, %.1f) px along u, (%.1f, %.1f) px along v; "
      "ink autocorrelation at the tile's period %.3f (u), %.3f (v); 3 px along the strokes "
      "%.3f\n",
      kFrameWidth, kFrameHeight, frame.tile_u_px.x, frame.tile_u_px.y, frame.tile_v_px.x,
      frame.tile_v_px.y, along_u, along_v, along_stroke);
  EXPECT_LE(along_u, kMaxPeriodCorrelation);
  EXPECT_LE(along_v, kMaxPeriodCorrelation);
  EXPECT_GE(along_stroke, 0.5);
}

TEST(StrokeTexture, MidToneStrokesAreManyLineSpacingsLong) {
  for (double tone : {0.4, 0.5, 0.6}) {
    const FlatFrame frame = render_flat_plane(tone);
    const InkRuns runs = ink_runs_along_x(frame.ink);
    std::printf(
        "flat plane tone %.2f: %zu runs along the hatch, median %.1f px; line spacing %.2f px; "
        "ratio %.1f\n",
        tone, runs.runs, runs.median_run_px, runs.line_spacing_px,
        runs.median_run_px / runs.line_spacing_px);
    EXPECT_GE(runs.median_run_px, kMinRunOverSpacing * runs.line_spacing_px) << "tone " << tone;
  }
}

}  // namespace
}  // namespace hatchlight::testing
