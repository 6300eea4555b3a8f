// "Model only what the scene needs" (issue 14): a 1.6-million-triangle scan (a bumpy sphere,
// written here as binary PLY once per test binary) is over the scene totals as loaded; fitted to
// a 320x180 view it is simplified to fit, drawn, and casts through its coarser caster mesh. Its
// shadow on the floor, drawn by the light depth pass (pcf) and by the volumes, must match the
// exact reference over the full-resolution file as model_render_test.cpp measures it (share of
// floor pixels on the other side of 0.5).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "render_test_support.h"
#include "frame/pass_invalidation.h"
#include "scene/model_detail.h"
#include "scene/scene_controls.h"
#include "scene/scene_totals.h"

namespace hatchlight::testing {
namespace {

constexpr int kScanWidth = 320;
constexpr int kScanHeight = 180;
constexpr int kScanFloorId = 1, kScanModelId = 2;    // object i has id i + 1
constexpr int kScanRings = 801, kScanAround = 1000;  // 2 · 1000 · 800 = 1 600 000 triangles

template <class T>
void append_bytes(std::string& bytes, const T& value) {
  bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
}

// A bumpy sphere of radius about 0.5 as binary little-endian PLY: poles once, each ring once.
void write_scan(const std::string& path) {
  std::string vertices, faces;
  auto vertex = [&](float theta, float phi) {
    const float r = 0.5f * (1.0f + 0.08f * std::sin(5.0f * theta) * std::cos(4.0f * phi));
    append_bytes(vertices, glm::vec3(r * std::sin(theta) * std::cos(phi), r * std::cos(theta),
                                     -r * std::sin(theta) * std::sin(phi)));
  };
  vertex(0.0f, 0.0f);
  for (int ring = 1; ring < kScanRings; ++ring) {
    for (int a = 0; a < kScanAround; ++a) {
      vertex(float(ring) / kScanRings * 3.14159265f, float(a) / kScanAround * 6.28318531f);
    }
  }
  vertex(3.14159265f, 0.0f);
  const int last = 1 + (kScanRings - 1) * kScanAround;
  size_t triangles = 0;
  auto face = [&](int a, int b, int c) {
    append_bytes(faces, std::uint8_t(3));
    for (int index : {a, b, c}) append_bytes(faces, std::int32_t(index));
    ++triangles;
  };
  auto at = [](int ring, int a) { return 1 + (ring - 1) * kScanAround + a % kScanAround; };
  for (int a = 0; a < kScanAround; ++a) {
    face(0, at(1, a), at(1, a + 1));
    for (int ring = 1; ring + 1 < kScanRings; ++ring) {
      face(at(ring, a), at(ring + 1, a), at(ring, a + 1));
      face(at(ring, a + 1), at(ring + 1, a), at(ring + 1, a + 1));
    }
    face(last, at(kScanRings - 1, a + 1), at(kScanRings - 1, a));
  }
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << (last + 1)
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << triangles
      << "\nproperty list uchar int vertex_indices\nend_header\n"
      << vertices << faces;
}

class DenseScan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    folder() = std::filesystem::temp_directory_path() /
               ("hatchlight-dense-scan-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder());
    ::setenv("HATCHLIGHT_CACHE_DIR", (folder() / "cache").c_str(), 1);
    write_scan((folder() / "scan.ply").string());
    std::ofstream(folder() / "scan.toml")
        << "[camera]\neye_m = [0.0, 1.3, 2.0]\ntarget_m = [0.0, 0.3, -0.3]\nfov_y_deg = 40.0\n\n"
           "[controls]\n\"light.azimuth\" = 40.0\n\"light.elevation\" = 40.0\n"
           "\"light.distance\" = 5.0\n\"light.radius\" = 0.0\n\n"
           "[[object]]\nname = \"floor\"\nmesh = \"plane\"\nsize_x_m = 4.0\nsize_z_m = 4.0\n"
           "casts_shadow = false\n\n"
           "[[object]]\nname = \"scan\"\nmodel = \"scan.ply\"\nfit_size_m = 1.0\n"
           "rest_on_floor = true\n";
  }
  static void TearDownTestSuite() {
    ::unsetenv("HATCHLIGHT_CACHE_DIR");
    std::error_code error;
    std::filesystem::remove_all(folder(), error);
  }
  static std::filesystem::path& folder() {
    static std::filesystem::path path;
    return path;
  }
  static std::string scene() { return (folder() / "scan.toml").string(); }
};

// Share of floor pixels whose side of 0.5 differs from the reference's.
struct Mismatch {
  double floor = 1.0;  // the scan's shadow on the floor
  double scan = 1.0;   // its shadow on itself, where the caster's deviation shows most
};
Mismatch mismatch_against(app::Exhibit& exhibit, const std::vector<float>& exact,
                          std::size_t& shadowed) {
  exhibit.renderer->render(exhibit.controls);
  const std::vector<int> ids = exhibit.renderer->read_object_ids();
  const std::vector<float> rendered = exhibit.renderer->read_visibility();
  std::size_t compared[3] = {}, differ[3] = {};
  shadowed = 0;
  for (std::size_t p = 0; p < exact.size(); ++p) {
    const int id = ids[p];
    if ((id != kScanFloorId && id != kScanModelId) || exact[p] < 0.0f || rendered[p] < 0.0f) {
      continue;
    }
    ++compared[id];
    shadowed += id == kScanFloorId && exact[p] < 0.5f;
    differ[id] += (rendered[p] < 0.5f) != (exact[p] < 0.5f);
  }
  EXPECT_GT(compared[kScanModelId], std::size_t(kScanWidth * kScanHeight / 20))
      << "the scan is drawn";
  auto share = [&](int id) {
    return compared[id] > 0 ? double(differ[id]) / double(compared[id]) : 1.0;
  };
  return {share(kScanFloorId), share(kScanModelId)};
}

TEST_F(DenseScan, IsSimplifiedToFitAndShadowsThroughItsCaster) {
  const reference::SceneView view = reference::open_scene_view(
      {.scene = scene(), .set = {}, .width_px = kScanWidth, .height_px = kScanHeight});
  ASSERT_GE(view.scene.objects[1].mesh.indices.size() / 3, 1'500'000u)
      << "the reference keeps the full resolution";
  const std::vector<float> exact =
      reference::render_visibility(view.scene, view.camera, view.light, {});
  app::Exhibit exhibit = open_test_exhibit(scene(), kScanWidth, kScanHeight, {"technique=pcf"});
  const scene::Scene& drawn = exhibit.renderer->scene();
  const scene::SceneTriangles triangles = scene::scene_triangles(drawn);
  EXPECT_GE(triangles.loaded, 1'500'000u);
  EXPECT_LE(triangles.drawn, scene::kMaxSceneTriangles);
  ASSERT_TRUE(drawn.objects[1].caster_mesh) << "the scan casts from its caster mesh";
  const std::size_t caster_triangles = drawn.objects[1].caster_mesh->indices.size() / 3;
  EXPECT_LT(caster_triangles, drawn.objects[1].mesh.indices.size() / 3);
  for (const char* technique : {"technique=pcf", "technique=volume"}) {
    const control::ChangeSet changes = scene::apply_tokens(exhibit.controls, {technique}, "test");
    exhibit.renderer->invalidate(frame::passes_invalidated_by(changes));
    std::size_t shadowed = 0;
    const Mismatch mismatch = mismatch_against(exhibit, exact, shadowed);
    std::printf(
        "%s: triangles=%s, caster %zu; %zu floor px shadowed; mismatched: floor %.3f %%, scan "
        "%.3f %%\n",
        technique, scene::triangles_field(drawn).c_str(), caster_triangles, shadowed,
        100.0 * mismatch.floor, 100.0 * mismatch.scan);
    EXPECT_EQ(exhibit.renderer->active_technique(), std::string(technique).substr(10));
    EXPECT_GT(shadowed, 500u) << "the scan's shadow is on the floor in view";
    EXPECT_LT(mismatch.floor, 0.02);
    // The scan's shadow on itself differs most near the terminator, by the technique's own
    // bias: 4.5 % (pcf) and 1.6 % (volume) with the drawn mesh casting; the caster adds 0.1 and
    // 0.8 points (measured on llvmpipe).
    EXPECT_LT(mismatch.scan, 0.06);
  }
}

}  // namespace
}  // namespace hatchlight::testing
