// Technique `planar` against analytic cases: a sphere over a plane under a point light (the
// shadow's radius is known); overlapping casters shaded once (against the same view with one
// of them casting nothing); a shadow running past a receiver's edge, a caster behind the
// receiver, a light below it; and the default exhibit against pcf on the flat receiver.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "analytic_shadows.h"
#include "render_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 320;
constexpr float kMarginFraction = 0.04f;  // see volume_shadows_test.cpp

std::string analytic_scene_path(const std::string& name) {
  return std::string(HATCHLIGHT_SOURCE_DIR) + "/config/scenes/analytic/" + name + ".toml";
}

struct Rendered {
  app::Exhibit exhibit;
  AnalyticScene analytic;
  std::vector<PredictedPixel> predicted;
  std::vector<float> visibility;
  std::vector<uint8_t> rgba;
};

Rendered render(const std::string& scene, const std::vector<std::string>& set) {
  Rendered out{open_test_exhibit(scene, kWidth, kHeight, set), {}, {}, {}, {}};
  out.exhibit.renderer->render(out.exhibit.controls);
  out.visibility = out.exhibit.renderer->read_visibility();
  out.rgba = out.exhibit.renderer->read_output_rgba();
  const scene::Scene& s = out.exhibit.renderer->scene();
  out.analytic = analytic_scene(s, out.exhibit.controls);
  out.predicted =
      predict_hard_shadows(out.analytic.casters, out.analytic.receivers, out.analytic.light_m,
                           s.camera.projection(float(kWidth) / float(kHeight)) * s.camera.view(),
                           kWidth, kHeight, kMarginFraction);
  return out;
}

TEST(PlanarShadows, SphereOverPlaneCastsTheDiscOfTheKnownRadius) {
  Rendered r = render(analytic_scene_path("sphere_over_plane"), {"technique=planar"});
  ASSERT_EQ(r.exhibit.renderer->active_technique(), "planar");
  const Agreement a = agreement(r.predicted, r.visibility);
  ASSERT_GT(a.shadowed, 1000u);
  EXPECT_GT(a.shadowed_fraction(), 0.995) << a.shadowed_dark << " of " << a.shadowed;
  EXPECT_GT(a.lit_fraction(), 0.995) << a.lit_bright << " of " << a.lit;
  const float expected_m = umbra_radius_m(r.analytic.casters.at(0),
                                          r.analytic.receivers.at(0).height_m, r.analytic.light_m);
  float farthest_dark_m = 0.0f, nearest_lit_m = 1e9f;
  for (size_t i = 0; i < r.predicted.size(); ++i) {
    if (r.predicted[i].receiver < 0 || r.visibility[i] < 0.0f) continue;
    const float d = std::hypot(r.predicted[i].point_m.x - r.analytic.light_m.x,
                               r.predicted[i].point_m.z - r.analytic.light_m.z);
    if (r.visibility[i] < 0.5f)
      farthest_dark_m = std::max(farthest_dark_m, d);
    else
      nearest_lit_m = std::min(nearest_lit_m, d);
  }
  EXPECT_NEAR(farthest_dark_m, expected_m, 0.03f * expected_m);
  EXPECT_NEAR(nearest_lit_m, expected_m, 0.03f * expected_m);
}

TEST(PlanarShadows, DirectionalLight) {
  Rendered r = render(analytic_scene_path("sphere_over_plane_sun"), {"technique=planar"});
  const Agreement a = agreement(r.predicted, r.visibility);
  ASSERT_GT(a.shadowed, 1000u);
  EXPECT_GT(a.shadowed_fraction(), 0.995) << a.shadowed_dark << " of " << a.shadowed;
  EXPECT_GT(a.lit_fraction(), 0.995) << a.lit_bright << " of " << a.lit;
}

TEST(PlanarShadows, OnlyOnEachReceiverOnlyFromInFrontOfIt) {
  // Upper plane (receiver 0) and lower disc (receiver 1): the edge sphere's projection onto
  // the plane runs past its rim, where the disc must show only its own projection; the
  // sphere under the plane must not shadow it.
  Rendered r = render(analytic_scene_path("planar_edges"), {});
  for (int receiver : {0, 1}) {
    const Agreement a = agreement(r.predicted, r.visibility, receiver);
    ASSERT_GT(a.shadowed, 300u) << "receiver " << receiver;
    ASSERT_GT(a.lit, 1000u) << "receiver " << receiver;
    EXPECT_GT(a.shadowed_fraction(), 0.995) << "receiver " << receiver;
    EXPECT_GT(a.lit_fraction(), 0.995) << "receiver " << receiver;
  }
}

// planar_edges with its right sphere drawn but casting nothing, as a temporary scene file.
std::string planar_edges_without_right_caster() {
  std::string scene = read_text_file(analytic_scene_path("planar_edges"));
  const std::size_t sphere = scene.find("name = \"right_sphere\"");
  const std::size_t casts = scene.find("casts_shadow = true", sphere);
  if (sphere == std::string::npos || casts == std::string::npos) return {};
  scene.replace(casts, std::string("casts_shadow = true").size(), "casts_shadow = false");
  return write_temp_scene(scene);
}

TEST(PlanarShadows, OverlappingCastersShadeOnce) {
  // Where the two spheres' shadows overlap, visibility and ink are those of a single shadow:
  // the same pixels drawn with the right sphere casting nothing (still drawn, so the G-buffer
  // is the same) show the same ink. Pixel for pixel, so the tonal art map's strokes cancel.
  Rendered r = render(analytic_scene_path("planar_edges"), {});
  const std::string one_caster_path = planar_edges_without_right_caster();
  ASSERT_FALSE(one_caster_path.empty()) << "planar_edges.toml no longer has right_sphere";
  Rendered one_caster = render(one_caster_path, {});
  auto inside = [&](const glm::vec3& p, const Sphere& s) {
    const glm::vec3 to_light = r.analytic.light_m - p;
    const float t =
        glm::clamp(glm::dot(s.centre_m - p, to_light) / glm::dot(to_light, to_light), 0.0f, 1.0f);
    return glm::distance(s.centre_m, p + t * to_light) < 0.9f * s.radius_m;
  };
  auto luminance = [](const std::vector<uint8_t>& rgba, size_t i) {
    return (rgba[i * 4] + rgba[i * 4 + 1] + rgba[i * 4 + 2]) / (3.0 * 255.0);
  };
  const Sphere& left = r.analytic.casters.at(0);
  const Sphere& right = r.analytic.casters.at(1);
  size_t both = 0;
  double difference = 0.0;
  for (size_t i = 0; i < r.predicted.size(); ++i) {
    if (r.predicted[i].shadow != Predicted::Shadowed || r.predicted[i].receiver != 0) continue;
    if (!inside(r.predicted[i].point_m, left) || !inside(r.predicted[i].point_m, right)) continue;
    ++both;
    EXPECT_EQ(r.visibility[i], 0.0f);
    EXPECT_EQ(one_caster.visibility[i], 0.0f);
    difference += std::abs(luminance(r.rgba, i) - luminance(one_caster.rgba, i));
  }
  ASSERT_GT(both, 200u) << "the shadows should overlap";
  // A second darkening where shadows overlap would differ by a tenth or more.
  EXPECT_LT(difference / double(both), 1.0 / 255.0) << "over " << both << " pixels";
}

TEST(PlanarShadows, NothingFromALightBelowTheReceiver) {
  Rendered r =
      render(analytic_scene_path("sphere_over_plane"), {"technique=planar", "light.elevation=-40"});
  size_t surface = 0, dark = 0;
  for (float v : r.visibility) {
    if (v < 0.0f) continue;
    ++surface;
    dark += v < 0.5f;
  }
  ASSERT_GT(surface, 10000u);
  EXPECT_EQ(dark, 0u);
}

TEST(PlanarShadows, DefaultExhibitAgreesWithPcfOnTheDisc) {
  Rendered pcf = render("default", {"technique=pcf"});
  Rendered planar = render("default", {"technique=planar"});
  // Only the disc is flat: the knot stays lit under planar (its self-shadow is pcf's alone),
  // so compare where pcf's pixels are the disc's, i.e. the knot's pixels masked out.
  std::vector<float> disc_only = pcf.visibility;
  for (size_t i = 0; i < disc_only.size(); ++i) {
    if (pcf.predicted[i].receiver < 0) disc_only[i] = -1.0f;
  }
  size_t compared = 0;
  const double agree =
      agreement_away_from_edges(disc_only, planar.visibility, kWidth, kHeight, compared);
  ASSERT_GT(compared, size_t(kWidth * kHeight / 8));
  EXPECT_GE(agree, 0.95) << "over " << compared << " pixels";
}

}  // namespace
}  // namespace hatchlight::testing
