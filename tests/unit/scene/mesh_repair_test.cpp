// The preparation of a model's triangles: on the shared real meshes (skipped when absent) and on
// small meshes made here, each with one known fault.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <array>
#include <iostream>

#include "model_test_files.h"
#include "scene/mesh_normals.h"
#include "scene/mesh_repair.h"
#include "scene/model_import.h"

namespace hatchlight::scene {
namespace {

ImportedModel one_mesh(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices) {
  ImportedModel model;
  model.meshes.push_back({"", std::move(positions), {}, std::move(indices)});
  return model;
}

RepairedMesh repaired_or_fail(const ImportedModel& model) {
  auto repaired = repair_mesh(model);
  EXPECT_TRUE(repaired.ok()) << (repaired.ok() ? "" : repaired.error());
  return repaired.ok() ? std::move(repaired).value() : RepairedMesh{};
}

RepairedMesh repaired_file(const std::string& path) {
  auto model = import_model_file(path, ModelLimits{});
  EXPECT_TRUE(model.ok()) << (model.ok() ? "" : model.error());
  if (!model.ok()) return {};
  RepairedMesh repaired = repaired_or_fail(model.value());
  std::cout << path << ": " << describe_repair(repaired.report) << "\n";
  return repaired;
}

// The signed volume (× 6) of a closed mesh: positive when it faces out.
double signed_volume6(const RepairedMesh& mesh) {
  double volume6 = 0.0;
  for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
    const glm::dvec3 a(mesh.positions[mesh.indices[i]]), b(mesh.positions[mesh.indices[i + 1]]),
        c(mesh.positions[mesh.indices[i + 2]]);
    volume6 += glm::dot(a, glm::cross(b, c));
  }
  return volume6;
}

// The file's own vertex lines ("v x y z"), which welding must come back to on a clean mesh.
std::size_t obj_vertex_lines(const std::string& path) {
  std::ifstream in(path);
  std::size_t count = 0;
  for (std::string line; std::getline(in, line);) count += line.rfind("v ", 0) == 0;
  return count;
}

TEST(MeshRepairRealMeshes, SpotIsClosedAndWeldsBackToItsVertices) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  HATCHLIGHT_SHARED_MESH_OR_SKIP(path, "spot.obj");
  const RepairedMesh spot = repaired_file(path);
  EXPECT_TRUE(spot.report.topology.closed());
  EXPECT_TRUE(spot.report.topology.manifold());
  EXPECT_EQ(spot.report.topology.components, 1u);
  EXPECT_EQ(spot.positions.size(), obj_vertex_lines(path));
  EXPECT_EQ(spot.report.degenerate_triangles + spot.report.repeated_triangles, 0u);
  EXPECT_GT(signed_volume6(spot), 0.0);
}

TEST(MeshRepairRealMeshes, TeapotIsOpen) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  HATCHLIGHT_SHARED_MESH_OR_SKIP(path, "teapot.obj");
  const RepairedMesh teapot = repaired_file(path);
  EXPECT_FALSE(teapot.report.topology.closed());
  EXPECT_GT(teapot.report.topology.boundary_edges, 0u);
  EXPECT_GT(teapot.report.topology.holes, 0u);
  EXPECT_GT(teapot.report.topology.components, 1u);  // lid and body are separate
}

TEST(MeshRepairRealMeshes, FandiskKeepsItsCreases) {
  if (!model_import_available()) GTEST_SKIP() << "built without assimp";
  HATCHLIGHT_SHARED_MESH_OR_SKIP(path, "fandisk.obj");
  const RepairedMesh fandisk = repaired_file(path);
  EXPECT_TRUE(fandisk.report.topology.closed());
  const Mesh smooth = smooth_normals(fandisk.positions, fandisk.indices, kDefaultCreaseAngleDeg);
  // Creases split vertices: more vertices than positions.
  EXPECT_GT(smooth.vertices.size(), fandisk.positions.size());
  // On every triangle whose face meets a neighbour at a crease, the normals at its corners stay
  // near its own face normal (within the crease angle); a fully smoothed mesh would bend them
  // halfway (~45° on fandisk's right-angled edges).
  std::size_t near_face = 0;
  for (std::size_t i = 0; i < smooth.indices.size(); i += 3) {
    const glm::vec3 a = smooth.vertices[smooth.indices[i]].position_m,
                    b = smooth.vertices[smooth.indices[i + 1]].position_m,
                    c = smooth.vertices[smooth.indices[i + 2]].position_m;
    const glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    bool all_near = true;
    for (int k = 0; k < 3; ++k) {
      all_near &= glm::dot(face, smooth.vertices[smooth.indices[i + k]].normal) >
                  std::cos(glm::radians(kDefaultCreaseAngleDeg));
    }
    near_face += all_near;
  }
  EXPECT_EQ(near_face, smooth.indices.size() / 3);
  // With no crease angle at all (everything smooth), the same mesh has no split vertices.
  const Mesh all_smooth = smooth_normals(fandisk.positions, fandisk.indices, 180.0f);
  EXPECT_EQ(all_smooth.vertices.size(), fandisk.positions.size());
}

TEST(MeshRepair, OppositeWindingAcrossASharedEdgeIsMadeConsistent) {
  // Two triangles of a square sharing the edge 1-2; the second runs it the same way as the first.
  const RepairedMesh square = repaired_or_fail(
      one_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {0, 1, 2, /* wrong: */ 1, 2, 3}));
  EXPECT_EQ(square.report.flipped_triangles, 1u);
  const glm::vec3 n0 =
      glm::cross(square.positions[square.indices[1]] - square.positions[square.indices[0]],
                 square.positions[square.indices[2]] - square.positions[square.indices[0]]);
  const glm::vec3 n1 =
      glm::cross(square.positions[square.indices[4]] - square.positions[square.indices[3]],
                 square.positions[square.indices[5]] - square.positions[square.indices[3]]);
  EXPECT_GT(glm::dot(n0, n1), 0.0f);
  EXPECT_EQ(square.report.topology.boundary_edges, 4u);
  EXPECT_EQ(square.report.topology.holes, 1u);
}

TEST(MeshRepair, AnInsideOutClosedMeshIsTurnedOutward) {
  test::TestTriangles sphere = test::uv_sphere(6, 8);
  for (std::size_t i = 0; i < sphere.indices.size(); i += 3) {
    std::swap(sphere.indices[i + 1], sphere.indices[i + 2]);
  }
  const RepairedMesh fixed = repaired_or_fail(one_mesh(sphere.positions, sphere.indices));
  EXPECT_TRUE(fixed.report.topology.closed());
  EXPECT_EQ(fixed.report.flipped_triangles, sphere.indices.size() / 3);
  EXPECT_GT(signed_volume6(fixed), 0.0);
}

TEST(MeshRepair, DuplicatesAreWeldedAndDegenerateAndRepeatedTrianglesDropped) {
  // A tetrahedron written with each corner its own vertex (as STL does), one corner off by a
  // rounding error, plus a zero-area triangle and a repeat of the first face.
  const std::vector<glm::vec3> corners{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::vector<std::array<int, 3>> faces{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;
  for (const auto& face : faces) {
    for (int corner : face) {
      indices.push_back(std::uint32_t(positions.size()));
      positions.push_back(corners[corner] + glm::vec3(positions.size() == 5 ? 1e-8f : 0.0f));
    }
  }
  positions.insert(positions.end(), {{0, 0, 0}, {0.5f, 0, 0}, {1, 0, 0}});  // on one line
  indices.insert(indices.end(), {12, 13, 14, /* repeat of face 0, other winding: */ 0, 1, 2});
  const RepairedMesh mesh = repaired_or_fail(one_mesh(positions, indices));
  EXPECT_EQ(mesh.positions.size(), 4u);
  EXPECT_EQ(mesh.report.degenerate_triangles, 1u);
  EXPECT_EQ(mesh.report.repeated_triangles, 1u);
  EXPECT_EQ(mesh.indices.size(), 12u);
  EXPECT_TRUE(mesh.report.topology.closed());
  EXPECT_NE(describe_repair(mesh.report).find("degenerate triangles dropped"), std::string::npos);
}

TEST(MeshRepair, NothingToDrawIsRefused) {
  auto repaired = repair_mesh(one_mesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {0, 1, 2, 0, 0, 1}));
  ASSERT_FALSE(repaired.ok());
  EXPECT_NE(repaired.error().find("nothing to draw"), std::string::npos) << repaired.error();
  auto empty = repair_mesh(ImportedModel{});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().find("nothing to draw"), std::string::npos) << empty.error();
}

TEST(MeshRepair, BadValuesAreRefusedWithWhere) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  auto out_of_range = repair_mesh(one_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 7}));
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_NE(out_of_range.error().find("index 7 of triangle 0"), std::string::npos);
  for (float bad : {nan, inf, 1e30f}) {
    auto refused = repair_mesh(one_mesh({{0, 0, 0}, {1, bad, 0}, {0, 1, 0}}, {0, 1, 2}));
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_NE(refused.error().find("vertex 1"), std::string::npos) << refused.error();
  }
}

}  // namespace
}  // namespace hatchlight::scene
