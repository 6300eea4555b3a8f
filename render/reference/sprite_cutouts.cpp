#include "reference/sprite_cutouts.h"

namespace hatchlight::reference {

SpriteCutOuts::SpriteCutOuts(const scene::Scene& scene, const WorldTriangles& triangles) {
  // collect_world_triangles keeps each object's triangles together and in mesh order.
  std::uint32_t previous_object = ~0u;
  std::size_t first_of_object = 0;
  for (std::size_t t = 0; t < triangles.triangles.size(); ++t) {
    const std::uint32_t object_index = triangles.object_index[t];
    if (object_index != previous_object) {
      previous_object = object_index;
      first_of_object = t;
    }
    const scene::SceneObject& object = scene.objects[object_index];
    if (object.sprite != scene::Sprite::Picture || !object.sprite_picture) continue;
    if (cut_of_triangle_.empty()) cut_of_triangle_.assign(triangles.triangles.size(), -1);
    const std::size_t in_mesh = (t - first_of_object) * 3;
    CutTriangle cut;
    for (int corner = 0; corner < 3; ++corner) {
      const scene::Vertex& vertex = object.mesh.vertices[object.mesh.indices[in_mesh + corner]];
      cut.uv[corner] = vertex.hatch_uv / object.sprite_hatch_per_uv;  // as sprite_alpha.glsl
    }
    cut.picture = object.sprite_picture;
    cut_of_triangle_[t] = std::int32_t(cut_.size());
    cut_.push_back(std::move(cut));
  }
}

bool SpriteCutOuts::opaque(std::uint32_t triangle, const glm::vec3& barycentric) const {
  if (cut_.empty() || cut_of_triangle_[triangle] < 0) return true;
  const CutTriangle& cut = cut_[std::size_t(cut_of_triangle_[triangle])];
  const glm::vec2 uv =
      barycentric.x * cut.uv[0] + barycentric.y * cut.uv[1] + barycentric.z * cut.uv[2];
  return scene::picture_covers(*cut.picture, uv);
}

}  // namespace hatchlight::reference
