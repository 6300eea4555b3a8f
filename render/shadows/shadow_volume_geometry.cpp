#include "shadows/shadow_volume_geometry.h"

#include <cstdlib>

namespace hatchlight::shadows {

void append_shadow_volume(const CasterMesh& caster, const glm::vec4& light, bool caps,
                          std::vector<int8_t>& weights, std::vector<SilhouetteEdge>& silhouette,
                          std::vector<glm::vec4>& out) {
  const EdgeAdjacency& adjacency = *caster.adjacency;
  adjacency.triangle_weights(light, weights);
  adjacency.silhouette(weights, silhouette);
  const glm::vec3 light_xyz(light);
  const bool directional = light.w == 0.0f;
  // Away from the light, at infinity.
  auto extruded = [&](const glm::vec3& p) {
    return glm::vec4(directional ? -light_xyz : p - light_xyz, 0.0f);
  };
  const std::vector<glm::vec3>& welded = adjacency.welded_positions();
  for (const SilhouetteEdge& edge : silhouette) {
    // Edge a -> b of a light-facing triangle (counter-clockwise from the light): the side
    // quad b, a, a∞, b∞ faces away from that triangle's interior, out of the volume.
    const glm::vec3& a = welded[edge.count > 0 ? edge.a : edge.b];
    const glm::vec3& b = welded[edge.count > 0 ? edge.b : edge.a];
    const glm::vec4 a_far = extruded(a), b_far = extruded(b);
    for (int k = std::abs(edge.count); k > 0; --k) {
      out.insert(out.end(), {glm::vec4(b, 1.0f), glm::vec4(a, 1.0f), a_far});
      if (!directional) out.insert(out.end(), {glm::vec4(b, 1.0f), a_far, b_far});
    }
  }
  if (!caps) return;
  const std::vector<glm::vec3>& positions = *caster.positions;
  const std::vector<uint32_t>& indices = *caster.indices;
  for (size_t t = 0; t < weights.size(); ++t) {
    if (weights[t] == 0) continue;
    const size_t first = size_t(adjacency.source_triangle(t)) * 3;
    glm::vec3 p0 = positions[indices[first]], p1 = positions[indices[first + 1]],
              p2 = positions[indices[first + 2]];
    if (weights[t] < 0) std::swap(p1, p2);  // a two-sided occluder seen from its back
    out.insert(out.end(), {glm::vec4(p0, 1.0f), glm::vec4(p1, 1.0f), glm::vec4(p2, 1.0f)});
    if (!directional) out.insert(out.end(), {extruded(p0), extruded(p2), extruded(p1)});
  }
}

}  // namespace hatchlight::shadows
