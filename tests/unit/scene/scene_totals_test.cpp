// Scene totals: each shape's size is known from its parameters before it is made, and a scene
// past a cap is refused with the numbers.
#include <gtest/gtest.h>

#include "scene/billboard.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "scene/scene_totals.h"

namespace hatchlight::scene {
namespace {

TEST(MeshSize, EachShapesCountIsTheMeshItMakes) {
  for (const SphereParams& params :
       {SphereParams{}, SphereParams{1.0f, 3, 2}, SphereParams{2.0f, 7, 5}}) {
    EXPECT_EQ(mesh_size(params), size_of(make_sphere(params)));
  }
  for (const DiscParams& params : {DiscParams{}, DiscParams{1.0f, 3, 1}, DiscParams{1.0f, 5, 4}}) {
    EXPECT_EQ(mesh_size(params), size_of(make_disc(params)));
  }
  for (const PlaneParams& params :
       {PlaneParams{}, PlaneParams{1.0f, 2.0f, 1}, PlaneParams{1.0f, 1.0f, 7}}) {
    EXPECT_EQ(mesh_size(params), size_of(make_plane(params)));
  }
  TrefoilParams trefoil;
  EXPECT_EQ(mesh_size(trefoil), size_of(make_trefoil_knot(trefoil)));
  trefoil.segments_along = 9;
  trefoil.segments_around = 3;
  EXPECT_EQ(mesh_size(trefoil), size_of(make_trefoil_knot(trefoil)));
  EXPECT_EQ(mesh_size(BoxParams{}), size_of(make_box(BoxParams{})));
  const glm::vec3 points[] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::array<uint32_t, 3> triangles[] = {{0, 1, 2}, {0, 2, 1}};
  EXPECT_EQ(triangle_mesh_size(2), size_of(make_triangle_mesh(points, triangles, 1.0f)));
  EXPECT_EQ(kBillboardMeshSize,
            size_of(make_billboard(BillboardParams{}, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}})));
}

TEST(MeshSize, BytesAreVerticesAndIndices) {
  EXPECT_EQ((MeshSize{10, 4}.bytes()), 10 * sizeof(Vertex) + 4 * 3 * sizeof(uint32_t));
}

TEST(SceneTotals, AddsUpToEachCapAndRefusesPastIt) {
  SceneTotals totals;
  EXPECT_EQ(totals.add("object[0] sphere", {kMaxSceneTriangles / 2, kMaxSceneTriangles - 1}),
            std::nullopt);
  EXPECT_EQ(totals.add("object[1] box", {24, 1}), std::nullopt);  // exactly at the cap
  const std::optional<std::string> over = totals.add("object[2] box", {24, 12});
  ASSERT_TRUE(over);
  EXPECT_EQ(*over,
            "the scene would have 1 048 588 triangles; at most 1 048 576 across all objects "
            "(object[2] box: 12)");
  EXPECT_EQ(totals.total().triangles, kMaxSceneTriangles);  // the refused object was not added

  SceneTotals vertices;
  const std::optional<std::string> too_many =
      vertices.add("object[0] triangles", {kMaxSceneVertices + 3, 1});
  ASSERT_TRUE(too_many);
  EXPECT_NE(too_many->find("1 048 579 vertices; at most 1 048 576"), std::string::npos)
      << *too_many;

  // Within both counts, over the bytes: vertex-heavy objects (3 vertices per triangle).
  SceneTotals bytes;
  std::optional<std::string> refused;
  int added = 0;
  while (!(refused = bytes.add("object[" + std::to_string(added) + "] triangles",
                               triangle_mesh_size(65536))))
    ++added;
  EXPECT_LE(bytes.total().bytes(), kMaxSceneMeshBytes);
  EXPECT_LE(bytes.total().vertices, kMaxSceneVertices);
  EXPECT_NE(
      refused->find("bytes of mesh data; at most 33 554 432 (32 MiB) across all objects (object[" +
                    std::to_string(added) + "] triangles: 7 077 888)"),
      std::string::npos)
      << *refused;
}

TEST(SceneTotals, ModelFilesAreCappedBeforeTheyAreFitted) {
  SceneTotals totals;
  EXPECT_FALSE(totals.add_loaded_model("object[0] scan", kMaxSceneLoadedModelTriangles - 10));
  EXPECT_EQ(totals.total().triangles, 0u) << "the drawn totals are counted once fitted";
  const std::optional<std::string> refused = totals.add_loaded_model("object[1] scan", 11);
  ASSERT_TRUE(refused);
  EXPECT_NE(refused->find("model files would have 4 194 305 triangles; at most 4 194 304 before "
                          "they are simplified (object[1] scan: 11)"),
            std::string::npos)
      << *refused;
  EXPECT_FALSE(totals.add_loaded_model("object[1] scan", 10));
}

TEST(SceneTotals, CountsReadExactly) {
  EXPECT_EQ(count_text(0), "0");
  EXPECT_EQ(count_text(999), "999");
  EXPECT_EQ(count_text(1000), "1 000");
  EXPECT_EQ(count_text(33554432), "33 554 432");
}

}  // namespace
}  // namespace hatchlight::scene
