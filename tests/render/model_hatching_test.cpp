// Hatching on model files follows their form (issue 14): on each shared real mesh present, at
// 320x180 with the `ink` style (light hatch along +u), the ink reproduces the tone target, a
// light moving 0.5 degrees a frame flips few of the model's pixels, and where the surface is
// clearly anisotropic (|k1| > 2 |k2|, |k1| above the curvature of a sphere the model's size) the
// strokes run along the projected direction of greatest curvature: measured per pixel of a CPU
// z-buffer of the drawn mesh, from the triangles' +u (their uv Jacobian) and from the rendered
// ink itself (the structure tensor of its tone), against the raw (unsmoothed) curvature tensor
// of the surface, its chart seams closed. The figures are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

#include "look_test_support.h"
#include "npr/tonal_art_map.h"
#include "npr/tone_reproduction.h"
#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "scene/mesh_curvature.h"
#include "scene/model_hatch_coordinates.h"

namespace hatchlight::testing {
namespace {

constexpr int kModelId = 1;  // the scene's only object
// 640x360: at 320x180 a model is a few thousand pixels, a handful of strokes per tone bin.
constexpr int kFrameWidth = 640;
constexpr int kFrameHeight = 360;
constexpr std::size_t kMinBinPixels = 300;
constexpr double kSigmaStrokeSpacings = 2.5;
// The bound, the default exhibit's 0.03. A chart's hatch coordinates are the projection
// of its positions (model_hatch_coordinates.h), so charts show different parts of the tonal art
// map's tile and a bin's mean is several parts', not one part's; but a 1 m model spans about half
// a tile and a few large charts still carry a bin. Measured: suzanne.obj 0.029, fandisk 0.027,
// the others 0.005-0.019; shifting every chart by a constant (8 shifts) moved the six models'
// worst between 0.022 and 0.032, so a change of layout can take a model past it.
constexpr double kMaxBinBias = 0.03;
constexpr int kFrames = 5;
constexpr double kAzimuthStepDeg = 0.5;
constexpr float kInkedTone = 0.5f;
// Issue 14's bound. Measured: suzanne.obj (967 coarse triangles, many small charts) 0.47 %, the
// others 0.24-0.41 % (suzanne 0.42-0.59 % over 8 constant shifts of the charts).
constexpr double kMaxFlippedShare = 0.005;
// Neighbouring pixels whose hatch coordinates differ by more than this many pixel steps: a jump.
constexpr float kSeamJumpSteps = 4.0f;
// The CPU's triangle per pixel and its affine uv are the GPU's within this (edges, perspective).
constexpr float kLodToleranceLevels = 0.5f;

// The model fitted to a metre, resting on y = 0 and centred on the y axis (files put their
// models anywhere: suzanne.obj is three units off its origin).
std::string scene_for(const std::filesystem::path& folder, const std::string& model,
                      const glm::vec2& offset_xz_m = glm::vec2(0.0f)) {
  const std::string path = (folder / "model.toml").string();
  std::ofstream(path) << "[camera]\neye_m = [0.0, 0.9, 2.2]\ntarget_m = [0.0, 0.45, 0.0]\n"
                         "fov_y_deg = 35.0\n\n"
                         "[controls]\n\"light.azimuth\" = 40.0\n\"light.elevation\" = 35.0\n"
                         "\"light.distance\" = 5.0\n\"light.radius\" = 0.0\n\n"
                         "[[object]]\nname = \"model\"\nmodel = \""
                      << model << "\"\nfit_size_m = 1.0\nrest_on_floor = true\ntranslate_m = ["
                      << offset_xz_m.x << ", 0.0, " << offset_xz_m.y << "]\n";
  return path;
}

std::string centred_scene_for(const std::filesystem::path& folder, const std::string& model) {
  const reference::SceneView placed = reference::open_scene_view({.scene = scene_for(folder, model),
                                                                  .set = {},
                                                                  .width_px = kFrameWidth,
                                                                  .height_px = kFrameHeight});
  const scene::SceneObject& object = placed.scene.objects.at(0);
  scene::Aabb box = scene::Aabb::empty();
  for (const scene::Vertex& v : object.mesh.vertices) {
    box.expand(glm::vec3(object.model * glm::vec4(v.position_m, 1.0f)));
  }
  return scene_for(folder, model, -glm::vec2(box.centre().x, box.centre().z));
}

double line_angle_deg(const glm::vec2& a, const glm::vec2& b) {
  const double c = std::abs(double(glm::dot(a, b))) / (double(glm::length(a) * glm::length(b)));
  return glm::degrees(std::acos(std::min(c, 1.0)));
}

double median(std::vector<double> values) {
  if (values.empty()) return 180.0;
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2),
                   values.end());
  return values[values.size() / 2];
}

struct Projected {
  glm::mat4 view_projection;
  int width, height;
  glm::vec2 direction(const glm::vec3& p, const glm::vec3& d, float step_m) const {
    glm::vec2 a, b;
    if (!to_window(view_projection, p, width, height, a) ||
        !to_window(view_projection, p + step_m * d, width, height, b)) {
      return glm::vec2(0.0f);
    }
    return b - a;
  }
};

// The mesh with each set of identical vertices (position and normal) made one; `index` maps
// the given mesh's vertices to the result's.
scene::Mesh closed_seams(const scene::Mesh& mesh, std::vector<std::uint32_t>& index) {
  std::map<std::array<float, 6>, std::uint32_t> first;
  scene::Mesh out;
  index.resize(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const scene::Vertex& v = mesh.vertices[i];
    const std::array<float, 6> key{v.position_m.x, v.position_m.y, v.position_m.z,
                                   v.normal.x,     v.normal.y,     v.normal.z};
    const auto [at, added] = first.emplace(key, std::uint32_t(out.vertices.size()));
    if (added) out.vertices.push_back(v);
    index[i] = at->second;
  }
  out.indices.reserve(mesh.indices.size());
  for (std::uint32_t i : mesh.indices) out.indices.push_back(index[i]);
  return out;
}

struct DirectionFigures {
  double median_u_deg = 180.0, median_ink_deg = 180.0, median_ink_u_deg = 180.0;
  std::size_t pixels = 0, ink_pixels = 0;
  // Pixels whose G-buffer level is off the one their triangle's own uv derivatives give: of all
  // the model's, and of those beside a jump of the hatch coordinates (a chart seam, a
  // silhouette).
  std::size_t lod_pixels = 0, lod_outliers = 0, seam_pixels = 0, seam_lod_outliers = 0;
};

// Per pixel of a CPU z-buffer of the drawn (world) mesh: the visible triangle, if anisotropic,
// its projected +u and projected direction of greatest curvature; and the ink's stroke
// direction there (the structure tensor's minor axis over a few pixels). And where the hatch
// coordinates jump between neighbouring pixels, whether the G-buffer's level jumps too.
DirectionFigures stroke_directions(const scene::SceneObject& object, const Projected& camera,
                                   const std::vector<float>& tone, const std::vector<int>& ids,
                                   const std::vector<float>& lods) {
  scene::Mesh world = object.mesh;
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(object.model)));
  for (scene::Vertex& v : world.vertices) {
    v.position_m = glm::vec3(object.model * glm::vec4(v.position_m, 1.0f));
    v.normal = glm::normalize(normal_matrix * v.normal);
  }
  // The reference is the surface's: estimated over the mesh with its chart seams closed again
  // (a seam's copies are exact copies; creases, whose copies' normals differ, stay split), so
  // each vertex's tensor sees all its faces, not one chart's side of them.
  // Estimated over the drawn mesh as it is, suzanne's (nearly every vertex on a seam) read
  // 14.8 degrees for what is 9.3 against its surface.
  std::vector<std::uint32_t> surface_index;
  const scene::Mesh surface = closed_seams(world, surface_index);
  const scene::PrincipalCurvatures k = scene::estimate_principal_curvatures(surface);
  const scene::Aabb box = [&] {
    scene::Aabb b = scene::Aabb::empty();
    for (const scene::Vertex& v : world.vertices) b.expand(v.position_m);
    return b;
  }();
  const float form_floor_per_m = 1.0f / box.radius_m(), step_m = 1e-3f * box.radius_m();
  const int w = camera.width, h = camera.height;
  std::vector<float> depth(std::size_t(w * h), std::numeric_limits<float>::max());
  std::vector<glm::vec2> u_px(std::size_t(w * h)), principal_px(std::size_t(w * h));
  std::vector<glm::vec2> uv_px(std::size_t(w * h));
  std::vector<float> uv_per_px(std::size_t(w * h), 0.0f);
  for (std::size_t t = 0; t + 2 < world.indices.size(); t += 3) {
    const scene::Vertex* v[3] = {&world.vertices[world.indices[t]],
                                 &world.vertices[world.indices[t + 1]],
                                 &world.vertices[world.indices[t + 2]]};
    glm::vec4 clip[3];
    glm::vec2 win[3];
    bool in_front = true;
    for (int c = 0; c < 3; ++c) {
      clip[c] = camera.view_projection * glm::vec4(v[c]->position_m, 1.0f);
      in_front = in_front && to_window(camera.view_projection, v[c]->position_m, w, h, win[c]);
    }
    if (!in_front) continue;
    const float area = (win[1].x - win[0].x) * (win[2].y - win[0].y) -
                       (win[2].x - win[0].x) * (win[1].y - win[0].y);
    if (area <= 0.0f) continue;  // back-facing (the meshes are wound counter-clockwise)
    float major = 0.0f, minor = 0.0f;
    glm::vec2 line(0.0f);
    const glm::vec3 centre = (v[0]->position_m + v[1]->position_m + v[2]->position_m) / 3.0f;
    const glm::vec2 reference_dir =
        camera.direction(centre, k.major_direction[surface_index[world.indices[t]]], step_m);
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t i = surface_index[world.indices[t + std::size_t(c)]];
      major += std::abs(k.major_per_m[i]) / 3.0f;
      minor += std::abs(k.minor_per_m[i]) / 3.0f;
      glm::vec2 d = camera.direction(centre, k.major_direction[i], step_m);
      if (glm::dot(d, reference_dir) < 0.0f) d = -d;
      line += d;
    }
    const bool anisotropic = major > 2.0f * minor && major > form_floor_per_m;
    const glm::vec2 u =
        camera.direction(centre, scene::hatch_u_direction(*v[0], *v[1], *v[2]), step_m);
    // The triangle's hatch coordinates per pixel (affine on screen: triangles are small).
    const glm::mat2 screen(win[1] - win[0], win[2] - win[0]);
    const glm::mat2 uv_edges(v[1]->hatch_uv - v[0]->hatch_uv, v[2]->hatch_uv - v[0]->hatch_uv);
    const glm::mat2 gradient = uv_edges * glm::inverse(screen);
    const float step_uv = std::max(glm::length(gradient[0]), glm::length(gradient[1]));
    const int x0 = std::max(0, int(std::floor(std::min({win[0].x, win[1].x, win[2].x})))),
              x1 = std::min(w - 1, int(std::ceil(std::max({win[0].x, win[1].x, win[2].x})))),
              y0 = std::max(0, int(std::floor(std::min({win[0].y, win[1].y, win[2].y})))),
              y1 = std::min(h - 1, int(std::ceil(std::max({win[0].y, win[1].y, win[2].y}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
        float b[3];
        for (int c = 0; c < 3; ++c) {
          const glm::vec2 &e0 = win[(c + 1) % 3], &e1 = win[(c + 2) % 3];
          b[c] = ((e1.x - e0.x) * (p.y - e0.y) - (p.x - e0.x) * (e1.y - e0.y)) / area;
        }
        if (b[0] < 0.0f || b[1] < 0.0f || b[2] < 0.0f) continue;
        const float z = b[0] * clip[0].z / clip[0].w + b[1] * clip[1].z / clip[1].w +
                        b[2] * clip[2].z / clip[2].w;
        const std::size_t at = std::size_t(y * w + x);
        if (z >= depth[at]) continue;
        depth[at] = z;
        u_px[at] = anisotropic ? u : glm::vec2(0.0f);
        principal_px[at] = anisotropic ? line : glm::vec2(0.0f);
        uv_px[at] = b[0] * v[0]->hatch_uv + b[1] * v[1]->hatch_uv + b[2] * v[2]->hatch_uv;
        uv_per_px[at] = step_uv;
      }
    }
  }
  DirectionFigures out;
  std::vector<double> u_angles, ink_angles, ink_u_angles;
  constexpr int kWindowPx = 3;
  for (int y = kWindowPx + 1; y < h - kWindowPx - 1; ++y) {
    for (int x = kWindowPx + 1; x < w - kWindowPx - 1; ++x) {
      const std::size_t at = std::size_t(y * w + x);
      if (ids[at] != kModelId || glm::length(principal_px[at]) <= 0.0f ||
          glm::length(u_px[at]) <= 0.0f) {
        continue;
      }
      u_angles.push_back(line_angle_deg(u_px[at], principal_px[at]));
      // The ink's structure tensor over the window; strokes run across its gradient.
      double jxx = 0, jxy = 0, jyy = 0;
      bool whole = true;
      for (int dy = -kWindowPx; dy <= kWindowPx && whole; ++dy) {
        for (int dx = -kWindowPx; dx <= kWindowPx; ++dx) {
          const std::size_t q = std::size_t((y + dy) * w + x + dx);
          if (ids[q] != kModelId || ids[q + 1] != kModelId || ids[q - 1] != kModelId ||
              ids[q + std::size_t(w)] != kModelId || ids[q - std::size_t(w)] != kModelId) {
            whole = false;
            break;
          }
          const double gx = 0.5 * (tone[q + 1] - tone[q - 1]);
          const double gy = 0.5 * (tone[q + std::size_t(w)] - tone[q - std::size_t(w)]);
          jxx += gx * gx;
          jxy += gx * gy;
          jyy += gy * gy;
        }
      }
      const double trace = jxx + jyy;
      const double spread = std::sqrt((jxx - jyy) * (jxx - jyy) + 4.0 * jxy * jxy);
      if (!whole || trace < 1e-3 || spread < 0.5 * trace) continue;  // no clear stroke there
      const double gradient_angle = 0.5 * std::atan2(2.0 * jxy, jxx - jyy);
      const glm::vec2 stroke(float(-std::sin(gradient_angle)), float(std::cos(gradient_angle)));
      ink_angles.push_back(line_angle_deg(stroke, principal_px[at]));
      ink_u_angles.push_back(line_angle_deg(stroke, u_px[at]));
    }
  }
  auto on_model = [&](std::size_t at) { return ids[at] == kModelId && uv_per_px[at] > 0.0f; };
  auto jumps = [&](std::size_t a, std::size_t b) {
    return on_model(b) && glm::length(uv_px[a] - uv_px[b]) >
                              kSeamJumpSteps * std::max(uv_per_px[a], uv_per_px[b]) + 0.05f;
  };
  std::vector<bool> seam(std::size_t(w * h), false);
  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      const std::size_t at = std::size_t(y * w + x);
      seam[at] = on_model(at) && (jumps(at, at + 1) || jumps(at, at - 1) ||
                                  jumps(at, at + std::size_t(w)) || jumps(at, at - std::size_t(w)));
    }
  }
  // The level the G-buffer should pick from the triangle's own uv derivatives (gbuffer.frag:
  // the larger screen axis's, in texels of the finest level: kTamTexelsPerHatchUnit a unit of
  // hatch coordinates), against the one it did.
  const npr::TonalArtMapParams map;
  const float max_lod = std::log2(float(map.size_texels));
  for (std::size_t at = 0; at < seam.size(); ++at) {
    if (!on_model(at) || lods[at] < 0.0f) continue;
    const float expected =
        glm::clamp(std::log2(uv_per_px[at] * float(npr::kTamTexelsPerHatchUnit)), 0.0f, max_lod);
    const bool off = std::abs(lods[at] - expected) > kLodToleranceLevels;
    out.lod_outliers += off;
    ++out.lod_pixels;
    if (!seam[at]) continue;
    ++out.seam_pixels;
    out.seam_lod_outliers += off;
  }
  out.pixels = u_angles.size();
  out.ink_pixels = ink_angles.size();
  out.median_u_deg = median(u_angles);
  out.median_ink_deg = median(ink_angles);
  out.median_ink_u_deg = median(ink_u_angles);
  return out;
}

class ModelHatching : public ::testing::TestWithParam<const char*> {
 protected:
  ScratchModelCache scratch_{"model-hatching"};
  const std::filesystem::path& folder_ = scratch_.folder();
};

TEST_P(ModelHatching, InkFollowsTheFormAndKeepsTheTone) {
  const std::string model =
      std::string(HATCHLIGHT_SOURCE_DIR) + "/../shared/data/meshes/" + GetParam();
  if (!std::filesystem::exists(model))
    GTEST_SKIP() << "no " << model << " (the shared test meshes)";
  app::Exhibit exhibit = open_test_exhibit(centred_scene_for(folder_, model), kFrameWidth,
                                           kFrameHeight, {"outline.enabled=false", "style=ink"});
  frame::Renderer& renderer = *exhibit.renderer;
  InkedFrame first = read_frame(exhibit);
  std::vector<float> target = renderer.read_tone_target(exhibit.controls);
  std::size_t model_px = 0;
  for (std::size_t p = 0; p < target.size(); ++p) {
    if (first.object_ids[p] != kModelId) target[p] = -1.0f;
    model_px += first.object_ids[p] == kModelId;
  }
  ASSERT_GT(model_px, std::size_t(kFrameWidth * kFrameHeight / 20)) << "the model is in view";

  const npr::TonalArtMap map = npr::generate_tonal_art_map(npr::TonalArtMapParams{});
  const double sigma_px =
      kSigmaStrokeSpacings * map.mean_stroke_spacing_texels[std::size_t(map.tone_count() / 2)];
  const npr::ToneReport tone =
      npr::compare_tone(first.tone, target, kFrameWidth, kFrameHeight, sigma_px);
  double worst_bias = 0.0;
  std::size_t bins_held = 0;
  for (const npr::ToneBin& bin : tone.bins) {
    if (bin.pixels < kMinBinPixels) continue;
    ++bins_held;
    worst_bias = std::max(worst_bias, std::abs(bin.bias));
  }

  const Projected camera{[&] {
                           const reference::CameraView view =
                               reference::camera_view(renderer.scene(), kFrameWidth, kFrameHeight);
                           return view.projection * view.view;
                         }(),
                         kFrameWidth, kFrameHeight};
  const DirectionFigures directions =
      stroke_directions(renderer.scene().objects.at(0), camera, first.tone, first.object_ids,
                        renderer.read_hatch_lods());

  double worst_flip = 0.0;
  InkedFrame previous = std::move(first);
  for (int frame = 1; frame < kFrames; ++frame) {
    apply(exhibit, {"light.azimuth=" + std::to_string(40.0 + kAzimuthStepDeg * frame)});
    InkedFrame current = read_frame(exhibit);
    std::size_t surface = 0, flipped = 0;
    for (std::size_t i = 0; i < current.tone.size(); ++i) {
      if (current.object_ids[i] != kModelId) continue;
      ++surface;
      flipped += (current.tone[i] < kInkedTone) != (previous.tone[i] < kInkedTone);
    }
    worst_flip = std::max(worst_flip, double(flipped) / double(std::max<std::size_t>(surface, 1)));
    previous = std::move(current);
  }
  std::printf(
      "%s: %zu px; tone RMSE %.4f, bias %+.4f, worst bin |bias| %.4f (%zu bins of >= %zu px); "
      "flips %.3f %% a frame at most; anisotropic %zu px: +u off the greatest curvature %.1f deg "
      "(median), ink %.1f deg over %zu px (ink off +u %.1f deg); %zu px beside a jump of the "
      "hatch coordinates, %zu of them (%zu of %zu px in all) with a level off their triangle's\n",
      GetParam(), model_px, tone.rmse, tone.bias, worst_bias, bins_held, kMinBinPixels,
      100.0 * worst_flip, directions.pixels, directions.median_u_deg, directions.median_ink_deg,
      directions.ink_pixels, directions.median_ink_u_deg, directions.seam_pixels,
      directions.seam_lod_outliers, directions.lod_outliers, directions.lod_pixels);
  EXPECT_LE(tone.rmse, 0.05);
  EXPECT_LE(worst_bias, kMaxBinBias);
  EXPECT_LE(worst_flip, kMaxFlippedShare);
  if (directions.pixels >= 200) {
    EXPECT_LE(directions.median_u_deg, 15.0);
  }
  if (directions.ink_pixels >= 200) {
    EXPECT_LE(directions.median_ink_deg, 15.0);
  }
  // The G-buffer's level comes from each triangle's own derivatives (a 2x2 quad is one
  // primitive's), so a seam's uv jump does not make its pixels coarse.
  EXPECT_LE(double(directions.seam_lod_outliers), 0.01 * double(directions.seam_pixels));
  EXPECT_TRUE(gl_clean());
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, ModelHatching,
                         ::testing::Values("spot.obj", "teapot.obj", "fandisk.obj", "suzanne.obj",
                                           "Cube/Cube.gltf", "box01.glb"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string name;
                           for (const char* c = info.param; *c != '\0' && *c != '.'; ++c) {
                             if (std::isalnum(static_cast<unsigned char>(*c))) name += *c;
                           }
                           return name;
                         });

}  // namespace
}  // namespace hatchlight::testing
