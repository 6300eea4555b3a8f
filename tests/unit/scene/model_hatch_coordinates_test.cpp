// Hatch coordinates grown as charts: isometric (uv lengths are metres x strokes_per_m), +u along
// the field, few charts where the field allows (one on a plane, a handful round a cylinder),
// every vertex index valid, and a cube's creases keep its faces apart.
#include "scene/model_hatch_coordinates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "analytic_surfaces.h"
#include "scene/mesh_normals.h"

namespace hatchlight::scene {
namespace {

using testing::cylinder_mesh;
using testing::saddle_mesh;
using testing::sphere_mesh;

constexpr float kStrokesPerM = 3.0f;

struct ChartQuality {
  double worst_stretch = 0.0;  // |uv length / (metres x strokes_per_m) - 1|, over all edges
  double median_stretch = 0.0;
  std::vector<glm::vec3> u_direction;  // per triangle, unit
};

ChartQuality quality_of(const Mesh& mesh) {
  ChartQuality out;
  std::vector<double> stretch;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_LT(mesh.indices[t + k], mesh.vertices.size());
      const Vertex& a = mesh.vertices[mesh.indices[t + k]];
      const Vertex& b = mesh.vertices[mesh.indices[t + (k + 1) % 3]];
      const double metres = glm::length(b.position_m - a.position_m);
      const double uv = glm::length(b.hatch_uv - a.hatch_uv);
      stretch.push_back(std::abs(uv / (metres * kStrokesPerM) - 1.0));
    }
    out.u_direction.push_back(glm::normalize(
        hatch_u_direction(mesh.vertices[mesh.indices[t]], mesh.vertices[mesh.indices[t + 1]],
                          mesh.vertices[mesh.indices[t + 2]])));
  }
  std::sort(stretch.begin(), stretch.end());
  out.worst_stretch = stretch.back();
  out.median_stretch = stretch[stretch.size() / 2];
  return out;
}

TEST(ModelHatchCoordinates, PlaneIsOneChartAroundUp) {
  Mesh mesh = saddle_mesh(0.0f, 0.0f, 1.0f, 10);
  const HatchChartReport report = assign_hatch_coordinates(mesh, kStrokesPerM);
  EXPECT_EQ(report.charts, 1u);
  EXPECT_EQ(report.seam_length_m, 0.0);
  EXPECT_EQ(mesh.vertices.size(), 11u * 11u) << "no vertex split";
  const ChartQuality quality = quality_of(mesh);
  EXPECT_LT(quality.worst_stretch, 1e-4);
  for (const glm::vec3& u : quality.u_direction) EXPECT_GT(std::abs(u.x), 0.9999f);
}

TEST(ModelHatchCoordinates, CylinderStrokesRunAroundIt) {
  Mesh mesh = cylinder_mesh(0.5f, 2.0f, 48, 24);
  const std::size_t triangles = mesh.indices.size() / 3;
  const HatchChartReport report = assign_hatch_coordinates(mesh, kStrokesPerM);
  std::printf("cylinder: %zu charts, seam %.3f m of %.2f m2\n", report.charts, report.seam_length_m,
              report.surface_m2);
  EXPECT_EQ(mesh.indices.size() / 3, triangles);
  EXPECT_LE(report.charts, 3u) << "the field is one loop around the axis";
  const ChartQuality quality = quality_of(mesh);
  EXPECT_LT(quality.median_stretch, 1e-3);
  EXPECT_LT(quality.worst_stretch, kVertexMismatchShare * 3.0);
  for (std::size_t t = 0; t < triangles; ++t) {
    EXPECT_LT(std::abs(quality.u_direction[t].y), std::sin(glm::radians(kMaxFieldTurnDeg)) + 0.01f)
        << "triangle " << t;
  }
}

TEST(ModelHatchCoordinates, SphereChartsStayIsometricAndNearTheirField) {
  Mesh mesh = sphere_mesh(1.0f, 64, 32);
  const std::size_t vertices = mesh.vertices.size();
  const HatchChartReport report = assign_hatch_coordinates(mesh, kStrokesPerM);
  std::printf("sphere: %zu charts, seam %.3f m of %.2f m2, %zu vertices split\n", report.charts,
              report.seam_length_m, report.surface_m2, mesh.vertices.size() - vertices);
  EXPECT_GT(report.charts, 1u) << "a sphere does not unfold into one plane within 12 degrees";
  const ChartQuality quality = quality_of(mesh);
  EXPECT_LT(quality.median_stretch, 0.01);
  EXPECT_LT(quality.worst_stretch, kVertexMismatchShare * 3.0);
}

TEST(ModelHatchCoordinates, CubeFacesAreChartsOfTheirOwn) {
  const std::vector<glm::vec3> corners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                          {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<std::uint32_t> indices = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                              3, 7, 6, 3, 6, 2, 0, 4, 7, 0, 7, 3, 1, 2, 6, 1, 6, 5};
  Mesh mesh = smooth_normals(corners, indices, kDefaultCreaseAngleDeg);
  const HatchChartReport report = assign_hatch_coordinates(mesh, kStrokesPerM);
  EXPECT_EQ(report.charts, 6u);
  const ChartQuality quality = quality_of(mesh);
  EXPECT_LT(quality.worst_stretch, 1e-4);
  for (std::size_t t = 0; t < quality.u_direction.size(); ++t) {
    const glm::vec3& a = mesh.vertices[mesh.indices[3 * t]].position_m;
    const glm::vec3 n =
        glm::normalize(glm::cross(mesh.vertices[mesh.indices[3 * t + 1]].position_m - a,
                                  mesh.vertices[mesh.indices[3 * t + 2]].position_m - a));
    // Sides: horizontal strokes (around up); top and bottom: along x.
    const glm::vec3 expected = std::abs(n.y) > 0.5f
                                   ? glm::vec3(1, 0, 0)
                                   : glm::normalize(glm::cross(glm::vec3(0, 1, 0), n));
    EXPECT_GT(std::abs(glm::dot(quality.u_direction[t], expected)), 0.9999f) << t;
  }
}

}  // namespace
}  // namespace hatchlight::scene

namespace hatchlight::scene {
namespace {

// The cache holds charts at one stroke per file unit and placement scales them
// (model_object.cpp): that is the same as growing them on the placed mesh.
TEST(ModelHatchCoordinates, ChartsDoNotDependOnScale) {
  Mesh file_units = testing::sphere_mesh(1.0f, 32, 16);
  const float metres_per_unit = 0.037f;
  Mesh placed = file_units;
  for (Vertex& v : placed.vertices) v.position_m *= metres_per_unit;
  const HatchChartReport cached = assign_hatch_coordinates(file_units, 1.0f);
  const HatchChartReport grown = assign_hatch_coordinates(placed, kStrokesPerM);
  EXPECT_EQ(cached.charts, grown.charts);
  ASSERT_EQ(file_units.vertices.size(), placed.vertices.size());
  ASSERT_EQ(file_units.indices, placed.indices);
  for (std::size_t i = 0; i < placed.vertices.size(); ++i) {
    const glm::vec2 scaled = file_units.vertices[i].hatch_uv * metres_per_unit * kStrokesPerM;
    EXPECT_LT(glm::length(scaled - placed.vertices[i].hatch_uv), 1e-4f) << i;
  }
}

}  // namespace
}  // namespace hatchlight::scene
