// The numerically hard cases (config/scenes/hard/): for each scene, every technique's
// visibility — the buffer the picture is shaded with — against the exact reference on the same
// pixels. Each must come with no GL error, finite values in [0, 1] on surfaces (−1 off them),
// and an error under its bound (hard light: % of pixels off by more than 0.5; soft light: mean
// absolute error), the bench's own metric (bench/visibility_error.h).
//
// The visibility target is 8-bit, so a NaN written by a shader cannot come back as NaN: it
// reads as some value in [0, 1] (0 on Mesa), which is why the bounds are what catches it. Each
// bound is also checked to be below 3/4 of what an all-lit or all-dark image scores, so a
// technique that lost its shadows, or drew nothing but shadow, fails.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bench/visibility_error.h"
#include "control/vocabulary.h"
#include "gl/gl.h"
#include "reference/reflection_image.h"
#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "../unit/scene/model_test_files.h"
#include "hard_model_files.h"
#include "render_test_support.h"
#include "scene/scene_controls.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 180;
constexpr int kReferenceStrataPerAxis = 8;  // soft cases: 64 rays per pixel
// A bound must stay below this share of an all-lit or all-dark image's score.
constexpr double kLoosest = 0.75;

struct HardCase {
  const char* scene;
  // Per technique: the most % of compared pixels off by > 0.5 when the scene's light is a
  // point (light.radius = 0), the most mean absolute error against the area reference when it
  // has a size. A technique may be followed by controls for that run alone: "volume
  // volume.mode=zfail".
  std::map<std::string, double> bound;
};

std::string scene_path(const char* name) {
  return std::string(HATCHLIGHT_SOURCE_DIR) + "/config/scenes/hard/" + name + ".toml";
}

// "volume volume.mode=zfail" → {"volume", {"volume.mode=zfail"}}.
std::pair<std::string, std::vector<std::string>> technique_and_controls(const std::string& key) {
  std::vector<std::string> words;
  for (size_t start = 0; start < key.size();) {
    const size_t end = std::min(key.find(' ', start), key.size());
    if (end > start) words.push_back(key.substr(start, end - start));
    start = end + 1;
  }
  const std::string technique = words.front();
  words.erase(words.begin());
  return {technique, words};
}

double headline(const bench::VisibilityError& e, bool soft) {
  return soft ? e.mean_abs_error : 100.0 * e.mismatch_fraction;
}

// The reference with every surface pixel replaced by `value`.
std::vector<float> flat_image(const std::vector<float>& exact, float value) {
  std::vector<float> flat = exact;
  for (float& v : flat) v = v < 0.0f ? v : value;
  return flat;
}

// Per technique, the most % of mirror pixels whose reflected visibility is off by > 0.5 from
// the reference's one bounce (`render --aux reflection` against `reference`'s reflection.pfm).
using ReflectionBounds = std::map<std::string, double>;

// Every technique of `c` (the scene at `path`) against the reference; with `reflection`, the
// mirrors' too.
void check_every_technique(const HardCase& c, const std::string& path,
                           const ReflectionBounds* reflection) {
  app::Exhibit exhibit = open_test_exhibit(path, kWidth, kHeight);
  const bool soft = exhibit.controls.number("light.radius") > 0.0;
  // Controls a technique's run sets (HardCase::bound) go back to the scene's for the next.
  const control::ControlState scene_controls = exhibit.controls;
  std::vector<std::string> restore;
  const reference::SceneView view = reference::open_scene_view(
      {.scene = path, .set = {}, .width_px = kWidth, .height_px = kHeight});
  const std::vector<float> exact = reference::render_visibility(
      view.scene, view.camera, view.light,
      {.mode = soft ? reference::LightMode::Area : reference::LightMode::Hard,
       .strata_per_axis = kReferenceStrataPerAxis});
  for (float v : exact) ASSERT_TRUE(std::isfinite(v)) << "the reference itself";
  const std::vector<float> exact_reflection =
      reflection == nullptr ? std::vector<float>{}
                            : reference::reflection_visibility(
                                  view.scene, view.camera, view.light,
                                  {.mode = reference::LightMode::Hard, .strata_per_axis = 1});
  if (reflection != nullptr) {
    const double lit = headline(
        bench::compare_visibility(flat_image(exact_reflection, 1.0f), exact_reflection), false);
    const double dark = headline(
        bench::compare_visibility(flat_image(exact_reflection, 0.0f), exact_reflection), false);
    std::printf("%s: in the mirror, an all-lit image scores %.4g, an all-dark one %.4g\n", c.scene,
                lit, dark);
    for (const auto& [technique, bound] : *reflection) {
      if (technique == "planar") continue;  // no planar receiver in a mirror (kMirrorCases)
      if (lit > 1.0) {
        EXPECT_LT(bound, kLoosest * lit) << technique << ": passes an all-lit mirror";
      }
      if (dark > 1.0) {
        EXPECT_LT(bound, kLoosest * dark) << technique << ": passes an all-dark one";
      }
    }
  }

  const double all_lit = headline(bench::compare_visibility(flat_image(exact, 1.0f), exact), soft);
  const double all_dark = headline(bench::compare_visibility(flat_image(exact, 0.0f), exact), soft);
  std::printf("%s: an all-lit image scores %.4g, an all-dark one %.4g\n", c.scene, all_lit,
              all_dark);

  for (const auto& [key, bound] : c.bound) {
    const auto [technique, controls] = technique_and_controls(key);
    EXPECT_LT(bound, kLoosest * all_dark)
        << technique << ": a bound this loose passes an all-dark image";
    if (all_lit > (soft ? 0.01 : 1.0)) {  // the case has shadows worth losing
      EXPECT_LT(bound, kLoosest * all_lit)
          << technique << ": a bound this loose passes an all-lit image";
    }
    // Each key once: this run's controls over the last run's restored to the scene's.
    std::map<std::string, std::string> assignments;
    for (const std::string& token : restore) {
      assignments[token.substr(0, token.find('='))] = token.substr(token.find('=') + 1);
    }
    restore.clear();
    for (const std::string& token : controls) {
      const std::string name = token.substr(0, token.find('='));
      assignments[name] = token.substr(token.find('=') + 1);
      restore.push_back(name + "=" + control::format_value(scene_controls.value(name)));
    }
    assignments["technique"] = technique;
    std::vector<std::string> tokens;
    for (const auto& [name, value] : assignments) tokens.push_back(name + "=" + value);
    control::ChangeSet changes = scene::apply_tokens(exhibit.controls, tokens, "test");
    exhibit.renderer->invalidate(frame::passes_invalidated_by(changes));
    exhibit.renderer->render(exhibit.controls);
    const std::vector<float> visibility = exhibit.renderer->read_visibility();
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << key;
    EXPECT_EQ(exhibit.renderer->active_technique(), technique) << "fell back";
    size_t out_of_range = 0;
    for (float v : visibility) out_of_range += !(v == -1.0f || (v >= 0.0f && v <= 1.0f));
    EXPECT_EQ(out_of_range, 0u) << key;
    const bench::VisibilityError error = bench::compare_visibility(visibility, exact);
    EXPECT_EQ(error.non_finite_px, 0u) << key;
    EXPECT_GT(error.compared_px, size_t(kWidth * kHeight / 8)) << key;
    const double measured = headline(error, soft);
    std::printf("%s, %s: %s %.4g (bound %.4g), p95 |error| %.3f\n", c.scene, key.c_str(),
                soft ? "mean |error|" : "% px off", measured, bound, error.p95_abs_error);
    EXPECT_LE(measured, bound) << c.scene << ", " << key;
    if (reflection == nullptr) continue;
    const std::vector<float> reflected =
        exhibit.renderer->read_reflection_visibility(exhibit.controls);
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR)) << technique;
    const bench::VisibilityError reflected_error =
        bench::compare_visibility(reflected, exact_reflection);
    EXPECT_EQ(reflected_error.non_finite_px, 0u) << technique;
    size_t shown = 0, exactly_shown = 0;
    for (size_t i = 0; i < reflected.size(); ++i) {
      shown += reflected[i] >= 0.0f;
      exactly_shown += exact_reflection[i] >= 0.0f;
    }
    // Where a mirror shows something: the same pixels to within its outline (edge pixels).
    EXPECT_NEAR(double(shown), double(exactly_shown), 0.03 * double(exactly_shown) + 2.0)
        << technique;
    const double reflected_off = 100.0 * reflected_error.mismatch_fraction;
    std::printf("%s, %s: reflection %% px off %.4g over %zu px (bound %.4g)\n", c.scene,
                technique.c_str(), reflected_off, reflected_error.compared_px,
                reflection->at(technique));
    EXPECT_LE(reflected_off, reflection->at(technique)) << c.scene << ", " << technique;
  }
}

class HardCases : public ::testing::TestWithParam<HardCase> {};

TEST_P(HardCases, EveryTechniqueFiniteAndWithinItsBound) {
  check_every_technique(GetParam(), scene_path(GetParam().scene), nullptr);
}

// Bounds: what each technique measured here (320x180, llvmpipe) with headroom for drivers
// and tessellation, rounded up; where a technique is far from exact, why.
const HardCase kCases[] = {
    // Planar leaves the ball's own far side lit (no self-shadowing).
    {"grazing_light",
     {{"planar", 0.8}, {"volume", 0.1}, {"map", 0.4}, {"pcf", 0.4}, {"pcss", 0.4}, {"area", 0.4}}},
    // pcss and area hand a light among its casters to the cube-mapped pcf (their one map holds
    // at most 120°; before, this case left 10.6 % of pixels unshadowed).
    {"light_near_occluder",
     {{"planar", 0.1}, {"volume", 0.1}, {"map", 0.1}, {"pcf", 0.1}, {"pcss", 0.1}, {"area", 0.1}}},
    {"camera_inside_volume",
     {{"planar", 0.1},
      {"volume", 0.1},
      {"map", 0.15},
      {"pcf", 0.15},
      {"pcss", 0.15},
      {"area", 0.15}}},
    {"near_plane_cuts_volume",
     {{"planar", 0.1}, {"volume", 0.1}, {"map", 0.1}, {"pcf", 0.1}, {"pcss", 0.1}, {"area", 0.1}}},
    // Planar shadows only the disc: the knot's shadows on itself are missing.
    {"directional_knot",
     {{"planar", 6.5}, {"volume", 0.1}, {"map", 1.5}, {"pcf", 1.5}, {"pcss", 1.5}, {"area", 1.5}}},
    // A 2048 map over a floor to the horizon: texels of metres at the dome's shadow tip. Planar
    // shadows only the floor (the dome's own shading side is missing).
    {"large_scale",
     {{"planar", 3.5}, {"volume", 0.1}, {"map", 0.8}, {"pcf", 0.8}, {"pcss", 0.8}, {"area", 0.8}}},
    // Soft: pcss, hardening at the contact, beats every hard technique; area is closest.
    {"contact",
     {{"planar", 0.005},
      {"volume", 0.005},
      {"map", 0.005},
      {"pcf", 0.005},
      {"pcss", 0.0025},
      {"area", 0.0015}}},
    {"zero_size_area_light",
     {{"planar", 0.1}, {"volume", 0.1}, {"map", 0.1}, {"pcf", 0.1}, {"pcss", 0.1}, {"area", 0.1}}},
    {"open_nonmanifold",
     {{"planar", 0.1}, {"volume", 0.1}, {"map", 0.1}, {"pcf", 0.1}, {"pcss", 0.1}, {"area", 0.1}}},
    {"degenerate_triangles",
     {{"planar", 0.1}, {"volume", 0.1}, {"map", 0.1}, {"pcf", 0.1}, {"pcss", 0.1}, {"area", 0.1}}},
    // Almost no shadow can be seen; none may appear where there is none.
    {"light_along_view",
     {{"planar", 0.2}, {"volume", 0.2}, {"map", 0.2}, {"pcf", 0.2}, {"pcss", 0.2}, {"area", 0.2}}},
};

INSTANTIATE_TEST_SUITE_P(Scenes, HardCases, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<HardCase>& info) {
                           return std::string(info.param.scene);
                         });

// Mirrors (issue 19): the picture's visibility as above, and the reflection's against the
// reference's one bounce, for every technique.
struct MirrorCase {
  const char* scene;
  std::map<std::string, double> bound;  // HardCase::bound
  ReflectionBounds reflection;
};

class MirrorHardCases : public ::testing::TestWithParam<MirrorCase> {};

TEST_P(MirrorHardCases, EveryTechniqueFiniteAndWithinItsBoundInTheMirrorToo) {
  const MirrorCase& c = GetParam();
  check_every_technique(HardCase{c.scene, c.bound}, scene_path(c.scene), &c.reflection);
}

// Bounds as above. In the mirror the map techniques are as far off as they are from the
// mirrored camera itself (measured: the same scene seen from the mirrored eye without the mirror
// scores 5.6 % for map): the reflection sees the casters' undersides, where the map's terminator
// falls. Planar shadows only planar receivers, and a mirror floor reflects none: it scores what
// an all-lit mirror does, and is held to that.
std::vector<MirrorCase> mirror_cases() {
  return {
      {"mirror_grazing",
       {{"planar", 2.0}, {"volume", 0.1}, {"map", 0.6}, {"pcf", 0.6}, {"pcss", 0.6}, {"area", 0.6}},
       {{"planar", 25.0},
        {"volume", 0.2},
        {"map", 7.0},
        {"pcf", 7.0},
        {"pcss", 7.0},
        {"area", 7.0}}},
      {"mirror_camera_in_plane",
       {{"planar", 2.4}, {"volume", 0.1}, {"map", 0.6}, {"pcf", 0.6}, {"pcss", 0.6}, {"area", 0.6}},
       {{"planar", 0.0},
        {"volume", 0.0},
        {"map", 0.0},
        {"pcf", 0.0},
        {"pcss", 0.0},
        {"area", 0.0}}},
      {"mirror_piercing",
       {{"planar", 0.6}, {"volume", 0.1}, {"map", 0.5}, {"pcf", 0.5}, {"pcss", 0.5}, {"area", 0.5}},
       {{"planar", 12.0},
        {"volume", 0.5},
        {"map", 6.0},
        {"pcf", 6.0},
        {"pcss", 6.0},
        {"area", 6.0}}},
  };
}

INSTANTIATE_TEST_SUITE_P(Scenes, MirrorHardCases, ::testing::ValuesIn(mirror_cases()),
                         [](const ::testing::TestParamInfo<MirrorCase>& info) {
                           return std::string(info.param.scene);
                         });

// Model files (issue 14), tests/render/hard_models/: not in config/scenes/hard, which ships,
// since each needs a file the package does not hold: the scan is written into the build tree
// here (its scene copied beside it), the teapot is read from ../shared, skipped when absent.
// The kiosk draws and casts from the models fitted to the view (model_detail.h); the reference
// casts against every triangle of the file.
struct ModelCase {
  const char* scene;
  std::map<std::string, double> bound;  // HardCase::bound
};

const std::string kModelScenes = std::string(HATCHLIGHT_SOURCE_DIR) + "/tests/render/hard_models/";
const std::string kBuiltModelScenes = std::string(HATCHLIGHT_BINARY_DIR) + "/hard_models/";

class ModelHardCases : public ::testing::TestWithParam<ModelCase> {
 protected:
  void SetUp() override { ::setenv("HATCHLIGHT_CACHE_DIR", "off", 1); }
  void TearDown() override { ::unsetenv("HATCHLIGHT_CACHE_DIR"); }
};

TEST_P(ModelHardCases, EveryTechniqueFiniteAndWithinItsBound) {
  const ModelCase& c = GetParam();
  const std::string name = c.scene;
  std::string path = kModelScenes + name + ".toml";
  if (name == "scan_mm") {
    std::filesystem::create_directories(kBuiltModelScenes);
    write_bumpy_scan_stl(kBuiltModelScenes + "scan_mm.stl");
    // Copied, then renamed: the _gles30 twin may be reading it meanwhile.
    const std::string copy = kBuiltModelScenes + "scan_mm.toml";
    const std::string temporary = copy + ".tmp-" + std::to_string(::getpid());
    std::filesystem::copy_file(path, temporary, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::rename(temporary, copy);
    path = copy;
  } else {
    HATCHLIGHT_SHARED_MESH_OR_SKIP(teapot, "teapot.obj");  // where the scene's path leads
  }
  check_every_technique(HardCase{c.scene, c.bound}, path, nullptr);
}

// Bounds as above. The maps and planar as on the shapes: the map's terminator on the bumps,
// planar's missing self-shadows. z-pass counts silhouettes of the model's coarser caster mesh;
// z-fail casts from the drawn mesh, since its near cap is the caster's lit side and where the
// drawn surface dipped inside a coarser one it shadowed itself in patches (2.7 % of the scan's
// pixels; shadows/shadow_volume_casters.h).
const ModelCase kModelCases[] = {
    // Measured: planar 3.31, maps 0.88–0.93, volume 0.12 in every mode (its drawn mesh is
    // simplified to 4 050 of 6 240 triangles; the reference casts from all of them).
    {"scan_mm",
     {{"planar", 4.5},
      {"volume", 0.2},
      {"volume volume.mode=zpass", 0.2},
      {"volume volume.mode=zfail", 0.2},
      {"map", 1.3},
      {"pcf", 1.3},
      {"pcss", 1.3},
      {"area", 1.3}}},
    // Measured: planar 1.09, maps 0.47–0.49, volume z-pass (auto) 0.17, z-fail 0.015.
    {"teapot_open",
     {{"planar", 1.6},
      {"volume", 0.25},
      {"volume volume.mode=zpass", 0.25},
      {"volume volume.mode=zfail", 0.1},
      {"map", 0.8},
      {"pcf", 0.8},
      {"pcss", 0.8},
      {"area", 0.8}}},
};

INSTANTIATE_TEST_SUITE_P(Models, ModelHardCases, ::testing::ValuesIn(kModelCases),
                         [](const ::testing::TestParamInfo<ModelCase>& info) {
                           return std::string(info.param.scene);
                         });

}  // namespace
}  // namespace hatchlight::testing
