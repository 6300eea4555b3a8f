// pcss and area against the exact reference (render/reference: the CPU ray caster's
// stratified disc-light visibility) on a sphere over a plane under a disc light straight
// above, whose penumbra is known in closed form: the cross-section through the light's axis
// is exact for a sphere, so the shadow is fully dark inside r_umbra and fully lit outside
// r_lit, the tangents from the disc's far and near edges. Measured on the very visibility
// buffer the hatching was shaded with.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "render_test_support.h"

namespace hatchlight::testing {
namespace {

// One pixel at this camera is about 1.2 cm on the plane.
constexpr int kWidth = 480;
constexpr int kHeight = 360;
// The reference: 12 × 12 stratified rays per pixel (visibility steps of 1/144).
constexpr int kReferenceStrataPerAxis = 12;
constexpr float kLightHeightM = 6.0f;  // the scenes' light.distance, straight above
constexpr float kLightRadiusM = 0.3f;  // the scenes' light.radius
constexpr float kSphereRadiusM = 0.5f;
// The shadow and its surroundings on the plane: errors are measured inside this radius, where
// the penumbra is (a whole-plane average would be diluted by lit floor).
constexpr float kMeasuredRadiusM = 1.2f;
constexpr float kProfileBinM = 0.005f;

std::string scene_path(const char* name) {
  return std::string(HATCHLIGHT_SOURCE_DIR) + "/config/scenes/analytic/" + name + ".toml";
}

struct Hover {
  const char* scene;
  float sphere_centre_m;
};
const Hover kOverPlane{"sphere_over_plane", 1.5f};
const Hover kOnPlane{"sphere_on_plane", 0.5f};

// Where a tangent from the light's point (x, height) to the sphere's cross-section (the
// circle at (0, centre), radius r) on its +x side meets the plane y = 0.
float tangent_on_plane(float light_x_m, float centre_m) {
  const glm::vec2 light(light_x_m, kLightHeightM), centre(0.0f, centre_m);
  const glm::vec2 to_centre = centre - light;
  const float half_angle = std::asin(kSphereRadiusM / glm::length(to_centre));
  const float direction = std::atan2(to_centre.y, to_centre.x) + half_angle;  // the +x side
  const glm::vec2 d(std::cos(direction), std::sin(direction));
  return light.x - light.y * d.x / d.y;
}
// The full penumbra on the plane: from the umbra (tangent from the disc's far edge) to lit
// (tangent from its near edge).
float umbra_radius_m(const Hover& hover) {
  return tangent_on_plane(kLightRadiusM, hover.sphere_centre_m);
}
float lit_radius_m(const Hover& hover) {
  return tangent_on_plane(-kLightRadiusM, hover.sphere_centre_m);
}

struct Images {
  std::vector<float> rendered;
  std::vector<float> reference;
  std::vector<float>
      radius_m;  // per pixel: distance on the plane from the light's foot; < 0 not plane
};

// The plane radius of each pixel centre; −1 where the camera sees the sphere (inflated by
// 2 cm: the mesh's silhouette is a polygon) or no plane.
std::vector<float> plane_radii(const reference::CameraView& camera, const Hover& hover) {
  const glm::mat4 inverse = glm::inverse(camera.projection * camera.view);
  std::vector<float> radii(size_t(kWidth) * kHeight, -1.0f);
  const glm::vec3 sphere(0.0f, hover.sphere_centre_m, 0.0f);
  const float sphere_r = kSphereRadiusM + 0.02f;
  for (int j = 0; j < kHeight; ++j) {
    for (int i = 0; i < kWidth; ++i) {
      const glm::vec2 ndc((float(i) + 0.5f) / kWidth * 2.0f - 1.0f,
                          (float(j) + 0.5f) / kHeight * 2.0f - 1.0f);
      const glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f);
      const glm::vec4 b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
      const glm::vec3 origin = glm::vec3(a) / a.w;
      const glm::vec3 dir = glm::normalize(glm::vec3(b) / b.w - origin);
      if (dir.y >= 0.0f) continue;
      const glm::vec3 oc = origin - sphere;
      const float half_b = glm::dot(oc, dir), c = glm::dot(oc, oc) - sphere_r * sphere_r;
      if (half_b * half_b - c >= 0.0f) continue;  // the ray meets the sphere first
      const glm::vec3 hit = origin + dir * (-origin.y / dir.y);
      if (std::abs(hit.x) > 2.9f || std::abs(hit.z) > 2.9f) continue;
      radii[size_t(j) * kWidth + size_t(i)] = std::hypot(hit.x, hit.z);
    }
  }
  return radii;
}

std::vector<float> rendered_visibility(const Hover& hover, const std::vector<std::string>& set) {
  app::Exhibit exhibit = open_test_exhibit(scene_path(hover.scene), kWidth, kHeight, set);
  exhibit.renderer->render(exhibit.controls);
  return exhibit.renderer->read_visibility();
}

Images render_and_reference(const Hover& hover, const std::vector<std::string>& set) {
  Images images;
  images.rendered = rendered_visibility(hover, set);
  const reference::SceneView view = reference::open_scene_view(
      {.scene = scene_path(hover.scene), .set = set, .width_px = kWidth, .height_px = kHeight});
  images.reference = reference::render_visibility(
      view.scene, view.camera, view.light,
      reference::LightSampling{.mode = reference::LightMode::Area,
                               .strata_per_axis = kReferenceStrataPerAxis});
  images.radius_m = plane_radii(view.camera, hover);
  return images;
}

bool measured(const Images& images, size_t p) {
  return images.radius_m[p] >= 0.0f && images.radius_m[p] < kMeasuredRadiusM &&
         images.rendered[p] >= 0.0f && images.reference[p] >= 0.0f;
}

float mean_absolute_error(const Images& images) {
  double sum = 0.0;
  size_t count = 0;
  for (size_t p = 0; p < images.rendered.size(); ++p) {
    if (!measured(images, p)) continue;
    sum += std::abs(images.rendered[p] - images.reference[p]);
    ++count;
  }
  EXPECT_GT(count, 10000u) << "too few plane pixels measured";
  return float(sum / double(count));
}

// The mean visibility per ring of the plane around the light's foot, in kProfileBinM bins
// (−1: no pixel in the ring).
std::vector<float> radial_profile(const Images& images, const std::vector<float>& visibility) {
  const size_t bins = size_t(kMeasuredRadiusM / kProfileBinM) + 1;
  std::vector<double> sum(bins, 0.0);
  std::vector<int> count(bins, 0);
  for (size_t p = 0; p < visibility.size(); ++p) {
    if (!measured(images, p)) continue;
    const size_t bin = size_t(images.radius_m[p] / kProfileBinM);
    sum[bin] += visibility[p];
    ++count[bin];
  }
  std::vector<float> profile(bins, -1.0f);
  for (size_t b = 0; b < bins; ++b) {
    if (count[b] > 0) profile[b] = float(sum[b] / count[b]);
  }
  return profile;
}

// The first radius at which the profile reaches `level` (linearly interpolated), if any.
std::optional<float> crossing_radius_m(const std::vector<float>& profile, float level) {
  float previous_r = 0.0f, previous_v = -1.0f;
  for (size_t b = 0; b < profile.size(); ++b) {
    if (profile[b] < 0.0f) continue;
    const float r = (float(b) + 0.5f) * kProfileBinM;
    if (profile[b] >= level) {
      if (previous_v < 0.0f) return r;
      return previous_r + (r - previous_r) * (level - previous_v) / (profile[b] - previous_v);
    }
    previous_r = r;
    previous_v = profile[b];
  }
  return std::nullopt;
}

struct Penumbra {
  float contour_m = 0.0f;  // where the visibility reaches 0.5
  float width_m = 0.0f;    // from 0.1 to 0.9
};

Penumbra penumbra(const Images& images, const std::vector<float>& visibility) {
  const std::vector<float> profile = radial_profile(images, visibility);
  const auto r10 = crossing_radius_m(profile, 0.1f), r50 = crossing_radius_m(profile, 0.5f),
             r90 = crossing_radius_m(profile, 0.9f);
  EXPECT_TRUE(r10 && r50 && r90) << "the profile never reaches 0.1, 0.5 or 0.9";
  if (!(r10 && r50 && r90)) return {};
  return {*r50, *r90 - *r10};
}

void expect_finite(const std::vector<float>& visibility) {
  size_t bad = 0;
  for (float v : visibility) bad += std::isfinite(v) ? 0 : 1;
  EXPECT_EQ(bad, 0u) << "NaN or Inf in the visibility read back";
}

struct SoftCase {
  Hover hover;
  std::vector<std::string> set;
  float max_mae;
  float contour_tolerance_m;
  float width_tolerance_m;
};

// Checks the reference against the closed form, then the technique against the reference.
void expect_matches_reference(const SoftCase& c) {
  const Images images = render_and_reference(c.hover, c.set);
  expect_finite(images.rendered);
  const Penumbra reference = penumbra(images, images.reference);
  const Penumbra rendered = penumbra(images, images.rendered);
  // The exact penumbra spans [umbra, lit]: the reference's 0.5 contour lies inside it and its
  // 10–90 % width is a good part of it (a bin and a pixel of slack).
  const float umbra = umbra_radius_m(c.hover), lit = lit_radius_m(c.hover);
  EXPECT_GT(reference.contour_m, umbra) << "reference contour inside the analytic umbra";
  EXPECT_LT(reference.contour_m, lit) << "reference contour outside the analytic penumbra";
  EXPECT_LT(reference.width_m, (lit - umbra) + 0.02f);
  EXPECT_GT(reference.width_m, 0.4f * (lit - umbra));
  const float mae = mean_absolute_error(images);
  EXPECT_LT(mae, c.max_mae);
  EXPECT_NEAR(rendered.contour_m, reference.contour_m, c.contour_tolerance_m);
  EXPECT_NEAR(rendered.width_m, reference.width_m, c.width_tolerance_m);
  std::printf(
      "%s, %s: analytic penumbra [%.3f, %.3f] m (full width %.3f); reference 0.5 at "
      "%.3f m, 10-90 %% width %.3f m; rendered 0.5 at %.3f m, width %.3f m; MAE %.4f\n",
      c.hover.scene, c.set.back().c_str(), umbra, lit, lit - umbra, reference.contour_m,
      reference.width_m, rendered.contour_m, rendered.width_m, mae);
}

// Tolerances (measured on llvmpipe at 480x360, map 1024 texels, in brackets): pcss MAE 0.02
// [0.012], 0.5 contour ±1 cm [0.3 cm], 10–90 width ±5 cm [+3.5 cm: the average blocker depth
// includes the sphere's near cap, so pcss overestimates the penumbra — a known PCSS error];
// area (64 samples) MAE 0.006 [0.003], contour ±0.5 cm [0.1 cm], width ±1 cm [0.2 cm].
TEST(SoftShadows, PcssPenumbraMatchesDiscLightReference) {
  expect_matches_reference({kOverPlane, {"technique=pcss"}, 0.02f, 0.01f, 0.05f});
}

TEST(SoftShadows, AreaPenumbraMatchesDiscLightReference) {
  expect_matches_reference(
      {kOverPlane, {"technique=area", "area.samples=64"}, 0.006f, 0.005f, 0.01f});
}

// A rectangle light, 0.6 m across world x (the light's tangent when it is straight above) by
// 0.15 m across z: `area` against the reference, and the reference's penumbra itself about four
// times wider across x than across z (a penumbra's width is the light's extent on that axis
// times (d_receiver − d_occluder) / d_occluder). Counted from the shadow's centre outwards
// along the screen row (world x) and down the screen column (world z, towards the camera,
// foreshortened by ~0.9).
TEST(SoftShadows, AreaRectangleLightMatchesReference) {
  const Hover under_rectangle{"sphere_under_rectangle_light", 1.5f};
  const Images images =
      render_and_reference(under_rectangle, {"technique=area", "area.samples=64"});
  expect_finite(images.rendered);
  const float mae = mean_absolute_error(images);
  const reference::SceneView view =
      reference::open_scene_view({.scene = scene_path(under_rectangle.scene),
                                  .set = {},
                                  .width_px = kWidth,
                                  .height_px = kHeight});
  const glm::vec4 clip =
      view.camera.projection * view.camera.view * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  const int cx = int((clip.x / clip.w * 0.5f + 0.5f) * kWidth);
  const int cy = int((clip.y / clip.w * 0.5f + 0.5f) * kHeight);
  auto penumbra_pixels = [&](int dx, int dy) {
    int count = 0;
    for (int x = cx, y = cy; x >= 0 && x < kWidth && y >= 0 && y < kHeight; x += dx, y += dy) {
      const float v = images.reference[size_t(y) * kWidth + size_t(x)];
      count += v > 0.02f && v < 0.98f;
    }
    return count;
  };
  const int across_x = penumbra_pixels(1, 0), across_z = penumbra_pixels(0, -1);
  std::printf("rectangle light: MAE %.4f; reference penumbra %d px across x, %d px across z\n", mae,
              across_x, across_z);
  EXPECT_LT(mae, 0.01f);
  EXPECT_GT(across_z, 2);
  EXPECT_GT(float(across_x), 2.5f * float(across_z));
}

// Contact: the shadow of a sphere resting on the plane is much harder than the hovering
// one's (its silhouette is about 0.55 m above the plane, not 1.55 m), and pcss follows.
TEST(SoftShadows, PcssHardensAtContact) {
  EXPECT_LT(lit_radius_m(kOnPlane) - umbra_radius_m(kOnPlane),
            0.5f * (lit_radius_m(kOverPlane) - umbra_radius_m(kOverPlane)));
  expect_matches_reference({kOnPlane, {"technique=pcss"}, 0.008f, 0.01f, 0.025f});
}

TEST(SoftShadows, AreaMoreSamplesComeCloserToReference) {
  const float mae_1 =
      mean_absolute_error(render_and_reference(kOverPlane, {"technique=area", "area.samples=1"}));
  const float mae_64 =
      mean_absolute_error(render_and_reference(kOverPlane, {"technique=area", "area.samples=64"}));
  std::printf("area MAE within %.1f m: N=1 %.4f, N=64 %.4f\n", kMeasuredRadiusM, mae_1, mae_64);
  EXPECT_LT(mae_64, 0.25f * mae_1);
}

// A directional disc light (orthographic maps, angular radius light.radius / light.distance):
// the mean error over every plane pixel that either image has in shadow. Measured [in
// brackets]: pcss 0.040, area (64 samples) 0.013; the hard `map` is 0.17 there.
float directional_shadow_error(const std::string& technique) {
  const Hover directional{"sphere_over_plane_directional", kOverPlane.sphere_centre_m};
  const Images images =
      render_and_reference(directional, {"technique=" + technique, "area.samples=64"});
  expect_finite(images.rendered);
  double sum = 0.0;
  size_t count = 0;
  for (size_t p = 0; p < images.rendered.size(); ++p) {
    const float rendered = images.rendered[p], reference = images.reference[p];
    if (images.radius_m[p] < 0.0f || rendered < 0.0f || reference < 0.0f) continue;
    if (rendered >= 0.999f && reference >= 0.999f) continue;
    sum += std::abs(rendered - reference);
    ++count;
  }
  EXPECT_GT(count, 5000u) << "the shadow is not on screen";
  std::printf("%s, directional disc light: MAE %.4f over %zu shadow pixels\n", technique.c_str(),
              sum / double(count), count);
  return float(sum / double(count));
}

TEST(SoftShadows, DirectionalDiscLightMatchesReference) {
  EXPECT_LT(directional_shadow_error("pcss"), 0.06f);
  EXPECT_LT(directional_shadow_error("area"), 0.02f);
}

// light.radius = 0: both reduce to the hard shadow map. The fraction of receiver pixels whose
// visibility differs from `map`'s by more than 0.5.
float fraction_differing_from_map(const std::string& technique) {
  const std::vector<float> hard =
      rendered_visibility(kOverPlane, {"light.radius=0", "technique=map"});
  const std::vector<float> soft =
      rendered_visibility(kOverPlane, {"light.radius=0", "technique=" + technique});
  expect_finite(soft);
  size_t differing = 0, receivers = 0;
  for (size_t p = 0; p < hard.size(); ++p) {
    if (hard[p] < 0.0f) continue;
    ++receivers;
    differing += std::abs(hard[p] - soft[p]) > 0.5f ? 1 : 0;
  }
  std::printf("%s with light.radius=0: %zu of %zu pixels differ from map by > 0.5\n",
              technique.c_str(), differing, receivers);
  return float(differing) / float(receivers);
}

TEST(SoftShadows, PcssWithZeroSizeLightIsHardMap) {
  EXPECT_LT(fraction_differing_from_map("pcss"), 0.002f);
}

TEST(SoftShadows, AreaWithZeroSizeLightIsHardMap) {
  EXPECT_LT(fraction_differing_from_map("area"), 0.0005f);
}

// The largest light the controls allow: clamped kernels, 256 maps, no NaN or Inf anywhere.
TEST(SoftShadows, LargestLightStaysFinite) {
  for (const char* technique : {"technique=pcss", "technique=area"}) {
    expect_finite(
        rendered_visibility(kOverPlane, {technique, "light.radius=5", "area.samples=256"}));
  }
}

}  // namespace
}  // namespace hatchlight::testing
