// Edge adjacency and silhouettes (Kim et al. multiplicities) on closed, open and
// non-manifold meshes with known silhouette counts.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>

#include "scene/procedural.h"
#include "shadows/edge_adjacency.h"

namespace hatchlight::shadows {
namespace {

constexpr float kToleranceM = 1e-5f;
const glm::vec4 kFromAbove(0.0f, 1.0f, 0.0f, 0.0f);  // directional, towards +y

std::vector<glm::vec3> positions_of(const scene::Mesh& mesh) {
  std::vector<glm::vec3> out;
  for (const scene::Vertex& v : mesh.vertices) out.push_back(v.position_m);
  return out;
}

std::vector<SilhouetteEdge> silhouette_for(const EdgeAdjacency& adjacency, const glm::vec4& light) {
  std::vector<int8_t> weights;
  std::vector<SilhouetteEdge> edges;
  adjacency.triangle_weights(light, weights);
  adjacency.silhouette(weights, edges);
  return edges;
}

// Signed multiplicity per directed welded-position edge, keyed by positions so meshes with
// different vertex numbering compare.
using EdgeKey = std::pair<std::tuple<float, float, float>, std::tuple<float, float, float>>;
std::map<EdgeKey, int> multiplicities(const EdgeAdjacency& adjacency, const glm::vec4& light) {
  std::map<EdgeKey, int> out;
  const auto& p = adjacency.welded_positions();
  auto key = [](const glm::vec3& v) { return std::make_tuple(v.x, v.y, v.z); };
  for (const SilhouetteEdge& e : silhouette_for(adjacency, light)) {
    // Canonical direction: lexicographically smaller position first.
    if (key(p[e.a]) < key(p[e.b])) {
      out[{key(p[e.a]), key(p[e.b])}] += e.count;
    } else {
      out[{key(p[e.b]), key(p[e.a])}] -= e.count;
    }
  }
  std::erase_if(out, [](const auto& entry) { return entry.second == 0; });
  return out;
}

TEST(EdgeAdjacency, WeldedUvSphereIsClosedWithItsEquatorAsSilhouette) {
  scene::SphereParams params;
  params.segments_around = 32;
  params.rings = 16;  // even: a ring of vertices on the equator
  const scene::Mesh sphere = scene::make_sphere(params);
  EdgeAdjacency adjacency(positions_of(sphere), sphere.indices, kToleranceM);
  EXPECT_TRUE(adjacency.closed());
  EXPECT_EQ(adjacency.open_edge_count(), 0u);
  EXPECT_EQ(adjacency.non_manifold_edge_count(), 0u);
  // The pole rows collapse under welding: 2 × around triangles dropped.
  EXPECT_EQ(adjacency.triangles().size(), sphere.indices.size() / 3 - 2 * 32);
  // Euler: a welded sphere is a genus-0 closed surface, V - E + F = 2.
  EXPECT_EQ(int(adjacency.welded_positions().size()) - int(adjacency.edge_count()) +
                int(adjacency.triangles().size()),
            2);
  const std::vector<SilhouetteEdge> edges = silhouette_for(adjacency, kFromAbove);
  ASSERT_EQ(edges.size(), 32u);
  for (const SilhouetteEdge& e : edges) {
    EXPECT_EQ(std::abs(e.count), 1);
    EXPECT_NEAR(adjacency.welded_positions()[e.a].y, 0.0f, 1e-5f) << "not on the equator";
    EXPECT_NEAR(adjacency.welded_positions()[e.b].y, 0.0f, 1e-5f) << "not on the equator";
  }
}

TEST(EdgeAdjacency, WithoutWeldingTheSeamLooksOpen) {
  const scene::Mesh sphere = scene::make_sphere({});
  EdgeAdjacency exact(positions_of(sphere), sphere.indices, 0.0f);
  EXPECT_FALSE(exact.closed() && exact.open_edge_count() == 0 &&
               exact.triangles().size() == sphere.indices.size() / 3 - 2 * 48)
      << "an unwelded UV sphere should show its seam or its collapsed poles";
}

TEST(EdgeAdjacency, OpenDiscOutlineIsTheSilhouetteFromEitherSide) {
  scene::DiscParams params;
  params.segments_around = 40;
  params.rings = 3;
  const scene::Mesh disc = scene::make_disc(params);
  EdgeAdjacency adjacency(positions_of(disc), disc.indices, kToleranceM);
  EXPECT_FALSE(adjacency.closed());
  EXPECT_EQ(adjacency.open_edge_count(), 40u);
  const auto above = multiplicities(adjacency, glm::vec4(0.3f, 5.0f, 0.2f, 1.0f));
  const auto below = multiplicities(adjacency, glm::vec4(0.3f, -5.0f, 0.2f, 1.0f));
  ASSERT_EQ(above.size(), 40u) << "only the 40 rim edges";
  ASSERT_EQ(below.size(), 40u);
  for (const auto& [edge, count] : above) {
    EXPECT_EQ(std::abs(count), 1);
    EXPECT_EQ(below.at(edge), -count) << "seen from below the outline runs the other way";
  }
}

TEST(EdgeAdjacency, FoldFacingBothWaysCountsItsHingeTwice) {
  // Two triangles hinged on the x axis, one facing +y and one tilted past vertical so it
  // faces away from a light above: an open mesh, each triangle a two-sided occluder.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0.5f, 0, 1}, {0.5f, 1, -0.2f}};
  const std::vector<uint32_t> indices = {0, 2, 1, 0, 1, 3};
  EdgeAdjacency adjacency(p, indices, kToleranceM);
  const glm::vec4 light(0.5f, 5.0f, -5.0f, 1.0f);  // above the flat triangle, behind the tilted
  std::vector<int8_t> weights;
  adjacency.triangle_weights(light, weights);
  ASSERT_EQ(weights[0], 1);
  ASSERT_EQ(weights[1], -1);
  const std::vector<SilhouetteEdge> edges = silhouette_for(adjacency, light);
  ASSERT_EQ(edges.size(), 5u);
  int hinge = 0;
  for (const SilhouetteEdge& e : edges) {
    if (std::min(e.a, e.b) == 0 && std::max(e.a, e.b) == 1)
      hinge = e.count;
    else
      EXPECT_EQ(std::abs(e.count), 1);
  }
  EXPECT_EQ(std::abs(hinge), 2);
}

// Two tetrahedra, outward-wound, that share the edge (0,0,0)-(1,0,0) only.
std::vector<glm::vec3> tetra_positions(float side) {
  return {{0, 0, 0}, {1, 0, 0}, {0.5f, side, 0.3f}, {0.5f, 0.4f * side, 1.0f * side}};
}
std::vector<uint32_t> tetra_indices(uint32_t base, bool flip) {
  std::vector<uint32_t> faces = {0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2};
  if (flip) {
    for (size_t i = 0; i < faces.size(); i += 3) std::swap(faces[i + 1], faces[i + 2]);
  }
  for (uint32_t& i : faces) i += base;
  return faces;
}

TEST(EdgeAdjacency, NonManifoldClosedEdgeSumsBothVolumes) {
  std::vector<glm::vec3> up = tetra_positions(1.0f), down = tetra_positions(-1.0f);
  // Wound outward: the "down" tetrahedron is mirrored, so its faces flip.
  std::vector<uint32_t> up_indices = tetra_indices(0, false), down_indices = tetra_indices(0, true);
  std::vector<glm::vec3> both = up;
  both.insert(both.end(), down.begin(), down.end());
  std::vector<uint32_t> both_indices = up_indices;
  for (uint32_t i : tetra_indices(4, true)) both_indices.push_back(i);

  EdgeAdjacency joined(both, both_indices, kToleranceM);
  EXPECT_TRUE(joined.closed()) << "orientations cancel on the shared edge too";
  EXPECT_EQ(joined.non_manifold_edge_count(), 1u);
  EXPECT_EQ(joined.open_edge_count(), 0u);
  EdgeAdjacency alone_up(up, up_indices, kToleranceM), alone_down(down, down_indices, kToleranceM);
  for (const glm::vec4& light :
       {glm::vec4(0.2f, 3.0f, 2.0f, 1.0f), glm::vec4(1.0f, 0.1f, 0.3f, 0.0f),
        glm::vec4(-2.0f, -1.0f, 0.5f, 1.0f)}) {
    auto expected = multiplicities(alone_up, light);
    for (const auto& [edge, count] : multiplicities(alone_down, light)) expected[edge] += count;
    std::erase_if(expected, [](const auto& entry) { return entry.second == 0; });
    EXPECT_EQ(multiplicities(joined, light), expected);
    EXPECT_FALSE(expected.empty());
  }
}

TEST(EdgeAdjacency, NonManifoldOpenFinsEachCastTheirOwnOutline) {
  // Three fins (single triangles) on one spine: an open, non-manifold edge of three sheets.
  const std::vector<glm::vec3> p = {
      {0, 0, 0}, {1, 0, 0}, {0.5f, 1, 0}, {0.5f, -0.5f, 0.8f}, {0.5f, -0.5f, -0.8f}};
  const std::vector<uint32_t> indices = {0, 1, 2, 0, 1, 3, 1, 0, 4};
  EdgeAdjacency adjacency(p, indices, kToleranceM);
  EXPECT_FALSE(adjacency.closed());
  EXPECT_EQ(adjacency.non_manifold_edge_count(), 1u);
  EXPECT_EQ(adjacency.open_edge_count(), 6u);
  const glm::vec4 light(0.3f, 2.0f, 3.0f, 1.0f);
  std::map<EdgeKey, int> expected;
  for (size_t t = 0; t < 3; ++t) {
    EdgeAdjacency fin(p, {indices[3 * t], indices[3 * t + 1], indices[3 * t + 2]}, kToleranceM);
    for (const auto& [edge, count] : multiplicities(fin, light)) expected[edge] += count;
  }
  std::erase_if(expected, [](const auto& entry) { return entry.second == 0; });
  EXPECT_EQ(multiplicities(adjacency, light), expected);
  EXPECT_EQ(expected.size() >= 6u, true);
}

}  // namespace
}  // namespace hatchlight::shadows
