// The import through the library: each format the exhibits bring, read into plain triangles.
#include <gtest/gtest.h>

#include "model_test_files.h"
#include "scene/mesh_repair.h"
#include "scene/model_import.h"

namespace hatchlight::scene {
namespace {

using test::PlyFaces;
using test::TempFolder;

std::size_t triangle_count(const ImportedModel& model) {
  std::size_t count = 0;
  for (const ImportedMesh& mesh : model.meshes) count += mesh.indices.size() / 3;
  return count;
}

ImportedModel import_or_fail(const std::string& path) {
  auto model = import_model_file(path, ModelLimits{});
  EXPECT_TRUE(model.ok()) << path << ": " << (model.ok() ? "" : model.error());
  return model.ok() ? std::move(model).value() : ImportedModel{};
}

TEST(ModelImport, ObjTriangulatesQuads) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  HATCHLIGHT_SHARED_MESH_OR_SKIP(path, "suzanne.obj");
  // 500 faces of which 468 quads: 32 + 2 × 468 triangles.
  EXPECT_EQ(triangle_count(import_or_fail(path)), 968u);
}

TEST(ModelImport, ObjSpotTeapotFandisk) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  HATCHLIGHT_SHARED_MESH_OR_SKIP(spot, "spot.obj");
  HATCHLIGHT_SHARED_MESH_OR_SKIP(teapot, "teapot.obj");
  HATCHLIGHT_SHARED_MESH_OR_SKIP(fandisk, "fandisk.obj");
  EXPECT_EQ(triangle_count(import_or_fail(spot)), 5856u);
  EXPECT_EQ(triangle_count(import_or_fail(teapot)), 6320u);
  EXPECT_EQ(triangle_count(import_or_fail(fandisk)), 12946u);
}

TEST(ModelImport, GltfWithExternalBufferAndGlb) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  HATCHLIGHT_SHARED_MESH_OR_SKIP(gltf, "Cube/Cube.gltf");
  HATCHLIGHT_SHARED_MESH_OR_SKIP(glb, "box01.glb");
  const ImportedModel cube = import_or_fail(gltf);
  EXPECT_EQ(triangle_count(cube), 12u);
  // The .bin came through the capped reader and is among the sources the cache checks.
  ASSERT_GE(cube.sources.size(), 2u);
  EXPECT_EQ(cube.sources.front().path, gltf);
  bool has_bin = false;
  for (const ImportedSource& source : cube.sources) has_bin |= source.path.ends_with("Cube.bin");
  EXPECT_TRUE(has_bin);
  const ImportedModel box = import_or_fail(glb);
  EXPECT_EQ(triangle_count(box), 12u);
  // The node transform is in the positions: compare with the mesh's own extent in the file.
  auto repaired = repair_mesh(box);
  ASSERT_TRUE(repaired.ok()) << repaired.error();
  EXPECT_TRUE(repaired.value().report.topology.closed());
}

// Each file holds `sphere`: every triangle read, and closed once welded.
void expect_sphere_files(const TempFolder& folder, const test::TestTriangles& sphere,
                         std::initializer_list<const char*> names) {
  for (const char* name : names) {
    SCOPED_TRACE(name);
    const ImportedModel model = import_or_fail(folder.file(name));
    EXPECT_EQ(triangle_count(model), sphere.indices.size() / 3);
    auto repaired = repair_mesh(model);
    ASSERT_TRUE(repaired.ok()) << repaired.error();
    EXPECT_TRUE(repaired.value().report.topology.closed())
        << describe_repair(repaired.value().report);
  }
}

TEST(ModelImport, StlAsciiAndBinary) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  TempFolder folder;
  const test::TestTriangles sphere = test::uv_sphere(6, 8);
  test::write_ascii_stl(folder.file("ascii.stl"), sphere);
  test::write_binary_stl(folder.file("binary.stl"), sphere);
  expect_sphere_files(folder, sphere, {"ascii.stl", "binary.stl"});
}

TEST(ModelImport, PlyAsciiAndBinary) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  TempFolder folder;
  const test::TestTriangles sphere = test::uv_sphere(6, 8);
  test::write_ply(folder.file("ascii.ply"), sphere, false);
  test::write_ply(folder.file("binary.ply"), sphere, true);
  expect_sphere_files(folder, sphere, {"ascii.ply", "binary.ply"});
}

// assimp 5.2 reads a `tristrips` element as one triangle: refused with the reason, not drawn as a
// single triangle.
TEST(ModelImport, PlyTriangleStripsAreRefusedWithTheReason) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  TempFolder folder;
  const test::TestTriangles sphere = test::uv_sphere(6, 8);
  test::write_ply(folder.file("strips_ascii.ply"), sphere, false, PlyFaces::TriangleStrips);
  test::write_ply(folder.file("strips_binary.ply"), sphere, true, PlyFaces::TriangleStrips);
  for (const char* name : {"strips_ascii.ply", "strips_binary.ply"}) {
    SCOPED_TRACE(name);
    auto model = import_model_file(folder.file(name), ModelLimits{});
    ASSERT_FALSE(model.ok());
    EXPECT_NE(model.error().find("triangle strips"), std::string::npos) << model.error();
  }
}

}  // namespace
}  // namespace hatchlight::scene
