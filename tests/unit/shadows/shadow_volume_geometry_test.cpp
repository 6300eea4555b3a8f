// Shadow-volume meshes: with caps they are closed and wound outward (so a two-sided
// stencil pass counts entries against exits), for closed and open casters, point and
// directional lights; without caps only the silhouette's sides remain.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "scene/procedural.h"
#include "shadows/shadow_volume_geometry.h"

namespace hatchlight::shadows {
namespace {

constexpr float kToleranceM = 1e-5f;
// Points at infinity are placed this far out along their direction to measure the volume.
constexpr float kFarM = 50.0f;

struct Caster {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> indices;
  EdgeAdjacency adjacency;
  explicit Caster(const scene::Mesh& mesh)
      : positions(positions_of(mesh)),
        indices(mesh.indices),
        adjacency(positions, indices, kToleranceM) {}
  static std::vector<glm::vec3> positions_of(const scene::Mesh& mesh) {
    std::vector<glm::vec3> out;
    for (const scene::Vertex& v : mesh.vertices) out.push_back(v.position_m);
    return out;
  }
  std::vector<glm::vec4> volume(const glm::vec4& light, bool caps) const {
    std::vector<int8_t> weights;
    std::vector<SilhouetteEdge> silhouette;
    std::vector<glm::vec4> out;
    append_shadow_volume({&adjacency, &positions, &indices}, light, caps, weights, silhouette, out);
    return out;
  }
};

glm::vec3 finite(const glm::vec4& v, const glm::vec4& light) {
  if (v.w != 0.0f) return glm::vec3(v);
  const glm::vec3 origin = light.w == 0.0f ? glm::vec3(0.0f) : glm::vec3(light);
  return origin + kFarM * glm::normalize(glm::vec3(v)) * (light.w == 0.0f ? 4.0f : 1.0f);
}

// Every directed edge is matched by its reverse (positions rounded: caps use the unwelded
// corners, sides the welded ones).
bool closed(const std::vector<glm::vec3>& triangles) {
  auto key = [](const glm::vec3& p) {
    return std::make_tuple(std::lround(p.x * 1e4f), std::lround(p.y * 1e4f),
                           std::lround(p.z * 1e4f));
  };
  std::map<std::pair<decltype(key(glm::vec3())), decltype(key(glm::vec3()))>, int> edges;
  for (size_t t = 0; t < triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      auto a = key(triangles[t + size_t(k)]), b = key(triangles[t + size_t((k + 1) % 3)]);
      if (a == b) continue;
      if (a < b)
        ++edges[{a, b}];
      else
        --edges[{b, a}];
    }
  }
  for (const auto& [edge, balance] : edges) {
    if (balance != 0) return false;
  }
  return true;
}

double signed_volume(const std::vector<glm::vec3>& triangles) {
  double volume = 0.0;
  for (size_t t = 0; t < triangles.size(); t += 3) {
    volume += double(glm::dot(triangles[t], glm::cross(triangles[t + 1], triangles[t + 2]))) / 6.0;
  }
  return volume;
}

std::vector<glm::vec3> finite_triangles(const std::vector<glm::vec4>& vertices,
                                        const glm::vec4& light) {
  std::vector<glm::vec3> out;
  for (const glm::vec4& v : vertices) out.push_back(finite(v, light));
  return out;
}

TEST(ShadowVolumeGeometry, CappedVolumesAreClosedAndWoundOutward) {
  scene::SphereParams sphere;
  sphere.segments_around = 24;
  sphere.rings = 12;
  scene::DiscParams disc;
  disc.segments_around = 24;
  disc.rings = 2;
  const Caster casters[] = {Caster(scene::make_sphere(sphere)), Caster(scene::make_disc(disc))};
  const glm::vec4 lights[] = {{0.4f, 4.0f, 0.3f, 1.0f},    // point above
                              {0.4f, -4.0f, 0.3f, 1.0f},   // point below (the disc's back)
                              {0.3f, 1.0f, -0.2f, 0.0f}};  // directional
  for (const Caster& caster : casters) {
    for (const glm::vec4& light : lights) {
      const std::vector<glm::vec3> triangles = finite_triangles(caster.volume(light, true), light);
      ASSERT_FALSE(triangles.empty());
      EXPECT_TRUE(closed(triangles)) << "light " << light.x << " " << light.y << " " << light.w;
      EXPECT_GT(signed_volume(triangles), 0.1) << "wound inward (light y " << light.y << ")";
    }
  }
}

TEST(ShadowVolumeGeometry, WithoutCapsOnlyTheSilhouetteSidesRemain) {
  scene::SphereParams params;
  params.segments_around = 24;
  params.rings = 12;
  const Caster sphere(scene::make_sphere(params));
  const glm::vec4 point(0.0f, 5.0f, 0.0f, 1.0f), directional(0.0f, 1.0f, 0.0f, 0.0f);
  // Light straight above: the silhouette is the equator's 24 edges (well, the ring the
  // tangent cone touches, above it for a point light): two triangles a side quad for a point
  // light, one (to a single point at infinity) for a directional light.
  EXPECT_EQ(sphere.volume(point, false).size(), 24u * 6u);
  EXPECT_EQ(sphere.volume(directional, false).size(), 24u * 3u);
}

}  // namespace
}  // namespace hatchlight::shadows
