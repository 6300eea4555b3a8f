#include "scene/model_hatch_coordinates.h"

#include <array>

namespace hatchlight::scene {
namespace {

// 0, 1, 2: the axis dropped (x, y, z), the one the face normal is most along.
int dominant_axis(const glm::vec3& normal) {
  const glm::vec3 n = glm::abs(normal);
  return n.x >= n.y && n.x >= n.z ? 0 : (n.y >= n.z ? 1 : 2);
}

}  // namespace

void assign_box_hatch_coordinates(Mesh& mesh, float strokes_per_m) {
  // The copy of each vertex for each dropped axis, made when first needed.
  std::vector<std::array<std::uint32_t, 3>> copies(mesh.vertices.size(), {~0u, ~0u, ~0u});
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 &a = mesh.vertices[mesh.indices[t]].position_m,
                    &b = mesh.vertices[mesh.indices[t + 1]].position_m,
                    &c = mesh.vertices[mesh.indices[t + 2]].position_m;
    const int drop = dominant_axis(glm::cross(b - a, c - a));
    const int u = drop == 0 ? 1 : 0, v = drop == 2 ? 1 : 2;
    for (std::size_t k = t; k < t + 3; ++k) {
      const std::uint32_t original = mesh.indices[k];
      std::uint32_t& copy = copies[original][drop];
      if (copy == ~0u) {
        const bool first_use =
            copies[original][0] == ~0u && copies[original][1] == ~0u && copies[original][2] == ~0u;
        copy = original;
        if (!first_use) {  // the original already serves another plane: a copy for this one
          copy = std::uint32_t(mesh.vertices.size());
          mesh.vertices.push_back(mesh.vertices[original]);
        }
        const glm::vec3& p = mesh.vertices[copy].position_m;
        mesh.vertices[copy].hatch_uv = glm::vec2(p[u], p[v]) * strokes_per_m;
      }
      mesh.indices[k] = copy;
    }
  }
}

}  // namespace hatchlight::scene
