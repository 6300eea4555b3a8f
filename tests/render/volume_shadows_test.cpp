// Technique `volume` against analytic cases: a sphere over a plane under a point light (the
// shadow's radius is known), z-pass and z-fail agreeing with the camera outside every
// volume, z-fail right (and z-pass wrong) with the camera inside one, a stack of 300
// overlapping volumes (8-bit wrapping counts), and the default exhibit against pcf.
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_shadows.h"
#include "npr/style.h"
#include "render_test_support.h"
#include "scene/procedural.h"
#include "scene/scene_controls.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 320;
// Tessellated spheres are inscribed polygons and pixels are finite: shadow edges are only
// judged this far (fraction of the caster's radius) from the exact edge.
constexpr float kMarginFraction = 0.04f;

std::string analytic_scene_path(const std::string& name) {
  return std::string(HATCHLIGHT_SOURCE_DIR) + "/config/scenes/analytic/" + name + ".toml";
}
std::string hard_scene_path(const std::string& name) {
  return std::string(HATCHLIGHT_SOURCE_DIR) + "/config/scenes/hard/" + name + ".toml";
}

glm::mat4 camera_view_projection(const scene::Scene& scene) {
  return scene.camera.projection(float(kWidth) / float(kHeight)) * scene.camera.view();
}

std::vector<float> render_visibility(app::Exhibit& exhibit) {
  exhibit.renderer->render(exhibit.controls);
  return exhibit.renderer->read_visibility();
}

std::vector<PredictedPixel> predict(const app::Exhibit& exhibit) {
  const scene::Scene& scene = exhibit.renderer->scene();
  const AnalyticScene analytic = analytic_scene(scene, exhibit.controls);
  return predict_hard_shadows(analytic.casters, analytic.receivers, analytic.light_m,
                              camera_view_projection(scene), kWidth, kHeight, kMarginFraction);
}

void expect_matches_prediction(const app::Exhibit& exhibit, const std::vector<float>& visibility,
                               const std::string& what) {
  const Agreement a = agreement(predict(exhibit), visibility);
  ASSERT_GT(a.shadowed, 1000u) << what << ": the shadow should be in view";
  ASSERT_GT(a.lit, 1000u) << what;
  EXPECT_GT(a.shadowed_fraction(), 0.995)
      << what << ": " << a.shadowed_dark << " of " << a.shadowed;
  EXPECT_GT(a.lit_fraction(), 0.995) << what << ": " << a.lit_bright << " of " << a.lit;
}

class SphereOverPlane : public ::testing::TestWithParam<const char*> {};

TEST_P(SphereOverPlane, ShadowIsTheDiscOfTheKnownRadius) {
  app::Exhibit exhibit =
      open_test_exhibit(analytic_scene_path("sphere_over_plane"), kWidth, kHeight,
                        {"technique=volume", std::string("volume.mode=") + GetParam()});
  const std::vector<float> visibility = render_visibility(exhibit);
  expect_matches_prediction(exhibit, visibility, GetParam());
  // The radius by similar triangles, against the farthest shadowed and nearest lit floor
  // points from the spot under the light.
  const AnalyticScene analytic = analytic_scene(exhibit.renderer->scene(), exhibit.controls);
  ASSERT_EQ(analytic.casters.size(), 1u);
  const float expected_m =
      umbra_radius_m(analytic.casters[0], analytic.receivers[0].height_m, analytic.light_m);
  const std::vector<PredictedPixel> predicted = predict(exhibit);
  float farthest_dark_m = 0.0f, nearest_lit_m = 1e9f;
  for (size_t i = 0; i < predicted.size(); ++i) {
    if (predicted[i].receiver < 0 || visibility[i] < 0.0f) continue;
    const float r = std::hypot(predicted[i].point_m.x - analytic.light_m.x,
                               predicted[i].point_m.z - analytic.light_m.z);
    if (visibility[i] < 0.5f)
      farthest_dark_m = std::max(farthest_dark_m, r);
    else
      nearest_lit_m = std::min(nearest_lit_m, r);
  }
  EXPECT_NEAR(farthest_dark_m, expected_m, 0.03f * expected_m);
  EXPECT_NEAR(nearest_lit_m, expected_m, 0.03f * expected_m);
}

INSTANTIATE_TEST_SUITE_P(Modes, SphereOverPlane, ::testing::Values("auto", "zpass", "zfail"));

TEST(ShadowVolumes, DirectionalLightInEveryMode) {
  for (const char* mode : {"auto", "zpass", "zfail"}) {
    app::Exhibit exhibit =
        open_test_exhibit(analytic_scene_path("sphere_over_plane_sun"), kWidth, kHeight,
                          {"technique=volume", std::string("volume.mode=") + mode});
    expect_matches_prediction(exhibit, render_visibility(exhibit), mode);
  }
}

TEST(ShadowVolumes, ZPassAndZFailAgreeWithTheCameraOutside) {
  for (const std::string& scene :
       {analytic_scene_path("sphere_over_plane"), std::string("default")}) {
    app::Exhibit zpass =
        open_test_exhibit(scene, kWidth, kHeight, {"technique=volume", "volume.mode=zpass"});
    app::Exhibit zfail =
        open_test_exhibit(scene, kWidth, kHeight, {"technique=volume", "volume.mode=zfail"});
    const std::vector<float> a = render_visibility(zpass), b = render_visibility(zfail);
    size_t surface = 0, differ = 0, shadowed = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i] < 0.0f) continue;
      ++surface;
      differ += (a[i] < 0.5f) != (b[i] < 0.5f);
      shadowed += a[i] < 0.5f;
    }
    ASSERT_GT(shadowed, 1000u) << scene;
    // Equal but for rounding where caps and sides meet silhouettes.
    EXPECT_LT(double(differ) / double(surface), 0.001)
        << scene << ": " << differ << " of " << surface;
  }
}

TEST(ShadowVolumes, ZFailIsRightWithTheCameraInsideAVolume) {
  for (const char* mode : {"zfail", "auto"}) {
    app::Exhibit exhibit = open_test_exhibit(hard_scene_path("camera_inside_volume"), kWidth,
                                             kHeight, {std::string("volume.mode=") + mode});
    expect_matches_prediction(exhibit, render_visibility(exhibit), mode);
  }
  // The case is a real one: z-pass, cut open by the near plane, inverts the shadow.
  app::Exhibit zpass = open_test_exhibit(hard_scene_path("camera_inside_volume"), kWidth, kHeight,
                                         {"volume.mode=zpass"});
  const Agreement a = agreement(predict(zpass), render_visibility(zpass));
  EXPECT_LT(a.shadowed_fraction(), 0.5) << "z-pass should fail with the camera inside";
}

TEST(ShadowVolumes, ThreeHundredOverlappingVolumesWrapCorrectly) {
  // One caster, 300 spheres on the light's axis: floor pixels under them lie inside all 300
  // volumes (a count of 300 wraps to 44, still non-zero), and the camera's rays to the lit
  // floor beyond cross all of them before reaching it.
  app::Exhibit exhibit = open_test_exhibit(analytic_scene_path("sphere_over_plane"), kWidth,
                                           kHeight, {"technique=volume"});
  scene::Scene stack = exhibit.renderer->scene();
  const AnalyticScene single = analytic_scene(stack, exhibit.controls);
  constexpr int kSpheres = 300;
  constexpr float kRadiusM = 0.3f, kLowestM = 1.0f, kStepM = 0.01f;
  scene::SphereParams params;
  params.radius_m = kRadiusM;
  params.segments_around = 24;
  params.rings = 12;
  const scene::Mesh one = scene::make_sphere(params);
  std::vector<Sphere> spheres;
  for (scene::SceneObject& object : stack.objects) {
    if (!object.casts_shadow) continue;
    object.mesh = {};
    object.model = glm::mat4(1.0f);
    for (int i = 0; i < kSpheres; ++i) {
      const glm::vec3 centre(single.light_m.x, kLowestM + kStepM * float(i), single.light_m.z);
      const uint32_t base = uint32_t(object.mesh.vertices.size());
      for (scene::Vertex v : one.vertices) {
        v.position_m += centre;
        object.mesh.vertices.push_back(v);
      }
      for (uint32_t index : one.indices) object.mesh.indices.push_back(base + index);
      spheres.push_back({centre, kRadiusM});
    }
  }
  ASSERT_EQ(spheres.size(), size_t(kSpheres));
  for (const char* mode : {"zpass", "zfail"}) {
    exhibit.renderer = std::make_unique<frame::Renderer>(stack, kWidth, kHeight,
                                                         std::vector<npr::Style>{npr::Style{}});
    scene::apply_tokens(exhibit.controls, {std::string("volume.mode=") + mode}, "test");
    const std::vector<float> visibility = render_visibility(exhibit);
    const std::vector<PredictedPixel> predicted =
        predict_hard_shadows(spheres, single.receivers, single.light_m,
                             camera_view_projection(stack), kWidth, kHeight, kMarginFraction);
    const Agreement a = agreement(predicted, visibility);
    ASSERT_GT(a.shadowed, 1000u);
    ASSERT_GT(a.lit, 1000u);
    EXPECT_GT(a.shadowed_fraction(), 0.995) << mode;
    EXPECT_GT(a.lit_fraction(), 0.995) << mode;
  }
}

TEST(ShadowVolumes, DefaultExhibitAgreesWithPcfAwayFromEdges) {
  app::Exhibit pcf = open_test_exhibit("default", kWidth, kHeight, {"technique=pcf"});
  app::Exhibit volume = open_test_exhibit("default", kWidth, kHeight, {"technique=volume"});
  const std::vector<float> reference = render_visibility(pcf), tested = render_visibility(volume);
  ASSERT_EQ(volume.renderer->active_technique(), "volume");
  size_t compared = 0;
  const double agree = agreement_away_from_edges(reference, tested, kWidth, kHeight, compared);
  ASSERT_GT(compared, size_t(kWidth * kHeight / 6));
  EXPECT_GE(agree, 0.95) << "over " << compared << " pixels";
}

}  // namespace
}  // namespace hatchlight::testing
