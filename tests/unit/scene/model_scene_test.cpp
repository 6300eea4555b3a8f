// [[object]] model = "PATH" in scene files: placement, the object fields, and every kind of bad
// model file refused as SCENE:LINE: object[i].model: PATH: message.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <limits>

#include "model_test_files.h"
#include "scene/mesh_simplify.h"
#include "scene/model_detail.h"
#include "scene/model_import.h"
#include "scene/scene.h"

namespace hatchlight::scene {
namespace {

using test::TempFolder;

class ModelScene : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!model_import_available()) GTEST_SKIP() << "built without assimp";
    ::setenv("HATCHLIGHT_CACHE_DIR", folder_.file("cache").c_str(), 1);
  }
  void TearDown() override { ::unsetenv("HATCHLIGHT_CACHE_DIR"); }

  // A scene of one object with these fields (line 5 holds `model`).
  std::string scene(const std::string& model, const std::string& fields = "") {
    const std::string path = folder_.file("scene.toml");
    test::write_text(
        path, "[camera]\neye_m = [0, 1, 5]\n\n[[object]]\nmodel = \"" + model + "\"\n" + fields);
    return path;
  }
  // The error loading `model` gives, which must start with the scene's file, line and field.
  std::string error_for(const std::string& model) {
    const std::string path = scene(model);
    try {
      load_scene_file(path);
    } catch (const SceneError& error) {
      const std::string prefix = path + ":5: object[0].model: " + model + ": ";
      EXPECT_EQ(std::string(error.what()).rfind(prefix, 0), 0u) << error.what();
      return std::string(error.what())
          .substr(std::min(prefix.size(), std::string(error.what()).size()));
    }
    ADD_FAILURE() << model << " was not refused";
    return {};
  }
  static Aabb world_bounds(const Scene& scene) { return scene.bounds(true, true); }

  TempFolder folder_;
};

TEST_F(ModelScene, FitSizeUnitsUpAxisAndFloor) {
  test::TestTriangles rod = test::uv_sphere(8, 8);
  for (glm::vec3& p : rod.positions) p.z *= 4.0f;  // 2 × 2 × 8 units, long along z
  test::write_binary_stl(folder_.file("rod.stl"), rod);

  const Scene fitted = load_scene_file(scene("rod.stl", "fit_size_m = 1.6\nup_axis = \"z\"\n"));
  const glm::vec3 fitted_extent = world_bounds(fitted).max_m - world_bounds(fitted).min_m;
  EXPECT_NEAR(fitted_extent.y, 1.6f, 1e-3f);  // the long axis is up now
  EXPECT_NEAR(fitted_extent.x, 0.4f, 1e-2f);

  const Scene centimetres = load_scene_file(scene("rod.stl", "units = \"cm\"\n"));
  const glm::vec3 cm_extent = world_bounds(centimetres).max_m - world_bounds(centimetres).min_m;
  EXPECT_NEAR(cm_extent.z, 0.08f, 1e-4f);

  const Scene resting =
      load_scene_file(scene("rod.stl",
                            "units = \"mm\"\nrest_on_floor = true\ntranslate_m = [1, 0.5, 0]\n"
                            "rotate_deg = [90, 0, 0]\ncasts_shadow = false\nglow = true\n"));
  EXPECT_NEAR(world_bounds(resting).min_m.y, 0.5f, 1e-5f);
  EXPECT_NEAR(world_bounds(resting).max_m.y - world_bounds(resting).min_m.y, 0.008f, 1e-5f);
  const SceneObject& object = resting.objects.at(0);
  EXPECT_FALSE(object.casts_shadow);
  EXPECT_TRUE(object.glow);
  EXPECT_TRUE(object.topology.closed());
  ASSERT_TRUE(object.imported.has_value());
  // Every vertex has stroke-unit hatch coordinates from its position.
  for (const Vertex& vertex : object.mesh.vertices) {
    EXPECT_TRUE(std::isfinite(vertex.hatch_uv.x) && std::isfinite(vertex.hatch_uv.y));
  }
}

TEST_F(ModelScene, UnknownAndBadFieldsFailAtTheirLine) {
  test::write_binary_stl(folder_.file("ball.stl"), test::uv_sphere(4, 6));
  EXPECT_THROW(load_scene_file(scene("ball.stl", "units = \"furlong\"\n")), SceneError);
  EXPECT_THROW(load_scene_file(scene("ball.stl", "up_axis = \"x\"\n")), SceneError);
  EXPECT_THROW(load_scene_file(scene("ball.stl", "mesh = \"box\"\n")), SceneError);
  try {
    load_scene_file(scene("ball.stl", "fit_sise_m = 1\n"));
    ADD_FAILURE();
  } catch (const SceneError& error) {
    EXPECT_NE(std::string(error.what()).find(":6: object[0].fit_sise_m"), std::string::npos)
        << error.what();
  }
}

TEST_F(ModelScene, MissingTruncatedAndCorruptFiles) {
  EXPECT_NE(error_for("missing.obj").find("No such file"), std::string::npos);
  const test::TestTriangles ball = test::uv_sphere(4, 6);
  // Binary STL that claims more triangles than it holds, and one that claims 2^32 - 1 (a 200 GB
  // file) in 84 bytes.
  test::write_binary_stl(folder_.file("truncated.stl"), ball, 1000);
  EXPECT_FALSE(error_for("truncated.stl").empty());
  test::write_binary_stl(folder_.file("claims.stl"), test::TestTriangles{}, 0xFFFFFFFFll);
  EXPECT_FALSE(error_for("claims.stl").empty());
  // PLY headers with absurd counts over a tiny body.
  test::write_ply(folder_.file("claims.ply"), ball, true, test::PlyFaces::Faces, 4000000000ll);
  EXPECT_NE(error_for("claims.ply").find("claims at least"), std::string::npos);
  test::write_ply(folder_.file("claims_ascii.ply"), ball, false, test::PlyFaces::Faces, 100000000);
  EXPECT_NE(error_for("claims_ascii.ply").find("claims at least"), std::string::npos);
  // A glTF whose buffer is a device: refused by kind, and named.
  test::write_text(
      folder_.file("device.gltf"),
      R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"zero"}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}],"accessors":[{"bufferView":0,)"
      R"("componentType":5126,"count":3,"type":"VEC3","max":[1,1,1],"min":[0,0,0]}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}],)"
      R"("scenes":[{"nodes":[0]}]})");
  std::filesystem::create_symlink("/dev/zero", folder_.file("zero"));
  EXPECT_NE(error_for("device.gltf").find("zero"), std::string::npos);
  // A header cut off before end_header (assimp 5.2 read past such a header: fuzz_model).
  test::write_text(folder_.file("cut.ply"),
                   "ply\nformat binary_little_endian 1.0\nelement vertex 3\nprope");
  EXPECT_NE(error_for("cut.ply").find("no end_header"), std::string::npos);
  test::write_text(folder_.file("garbage.glb"),
                   "glTF\x02\0\0\0\xff\xff\xff\xff" + std::string(40, 'x'));
  EXPECT_FALSE(error_for("garbage.glb").empty());
  test::write_text(folder_.file("garbage.gltf"),
                   "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [");
  EXPECT_FALSE(error_for("garbage.gltf").empty());
  test::write_text(folder_.file("empty.obj"), "");
  EXPECT_FALSE(error_for("empty.obj").empty());
  test::write_text(folder_.file("model.txt"), "v 0 0 0\n");
  EXPECT_NE(error_for("model.txt").find("expected .gltf"), std::string::npos);
}

// The totals apply to what is drawn: a model once it is fitted to the view (model_detail.h);
// without a simplifier, once its triangles are known. A full scene refuses one more.
TEST_F(ModelScene, SceneTotalsApplyToWhatIsDrawn) {
  test::write_binary_stl(folder_.file("ball.stl"), test::uv_sphere(4, 6));
  const std::string path = folder_.file("full.toml");
  test::write_text(path,
                   "[camera]\neye_m = [0, 1, 5]\n\n[[object]]\nmesh = \"sphere\"\n"
                   "segments_around = 1024\nrings = 512\n\n[[object]]\nmodel = \"ball.stl\"\n");
  try {
    if (mesh_simplification_available()) {
      Scene scene = load_scene_file(path);
      fit_models_to_view(scene, 320, 180);
    } else {
      load_scene_file(path);
    }
    ADD_FAILURE() << "a scene over the totals loaded";
  } catch (const SceneError& error) {
    const std::string where = mesh_simplification_available()
                                  ? "full.toml: drawn at 320x180, the scene would have 1 048 6"
                                  : ":10: object[1].model: ball.stl: the scene would have 1 048 6";
    EXPECT_NE(std::string(error.what()).find(where), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("triangles; at most 1 048 576"), std::string::npos);
  }
}

// A fitted model is cached beside the prepared one: the next load at the same size reads the
// very meshes the first made; a damaged file is ignored and made again; another size is
// another fit.
TEST_F(ModelScene, FittedMeshesAreCachedPerSize) {
  if (!mesh_simplification_available()) GTEST_SKIP() << "built without meshoptimizer";
  test::write_binary_stl(folder_.file("ball.stl"), test::uv_sphere(64, 96));
  const std::string path = scene("ball.stl", "fit_size_m = 1.0\n");
  auto fitted = [&](int width_px) {
    Scene scene = load_scene_file(path);
    fit_models_to_view(scene, width_px, width_px * 9 / 16);
    return std::move(scene.objects[0]);
  };
  auto fitted_files = [&] {
    std::size_t count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder_.file("cache/models"))) {
      count += entry.is_regular_file();
    }
    return count - 1;  // the prepared model's own file
  };
  const SceneObject first = fitted(320);
  ASSERT_TRUE(first.caster_mesh);
  ASSERT_LT(first.mesh.indices.size(), test::uv_sphere(64, 96).indices.size()) << "simplified";
  EXPECT_EQ(fitted_files(), 2u) << "drawn and caster";
  auto same = [](const Mesh& a, const Mesh& b) {
    return a.indices == b.indices && a.vertices.size() == b.vertices.size() &&
           std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)) ==
               0;
  };
  const SceneObject again = fitted(320);
  EXPECT_TRUE(same(again.mesh, first.mesh));
  EXPECT_TRUE(same(*again.caster_mesh, *first.caster_mesh));
  EXPECT_EQ(fitted_files(), 2u) << "read, not made again";
  for (const auto& entry : std::filesystem::directory_iterator(folder_.file("cache/models"))) {
    std::filesystem::resize_file(entry.path(), std::filesystem::file_size(entry.path()) / 2);
  }
  const SceneObject damaged = fitted(320);
  EXPECT_TRUE(same(damaged.mesh, first.mesh));
  EXPECT_TRUE(same(*damaged.caster_mesh, *first.caster_mesh));
  const SceneObject larger = fitted(640);
  EXPECT_GT(larger.mesh.indices.size(), first.mesh.indices.size());
  EXPECT_EQ(fitted_files(), 4u);
}

TEST_F(ModelScene, HostileValues) {
  test::write_text(folder_.file("index.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n");
  EXPECT_FALSE(error_for("index.obj").empty());
  test::write_text(folder_.file("nan.obj"), "v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_FALSE(error_for("nan.obj").empty());
  test::write_text(folder_.file("huge.obj"), "v 1e30 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(error_for("huge.obj").find("from the origin"), std::string::npos);
  test::write_text(folder_.file("flat.obj"), "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_NE(error_for("flat.obj").find("nothing to draw"), std::string::npos);
  test::write_text(folder_.file("lines.obj"), "v 0 0 0\nv 1 0 0\nl 1 2\n");
  EXPECT_NE(error_for("lines.obj").find("nothing to draw"), std::string::npos);
}

}  // namespace
}  // namespace hatchlight::scene
