#pragma once
// Billboards whose sprite is a picture (`sprite = "PATH.png"`) are cut out by its alpha in the
// G-buffer and the light's depth map; the ray caster cuts them the same way, so a ray through a
// transparent texel passes on (to what lies behind for the camera, to the light for a shadow
// ray). The test is scene::picture_covers at the hit's sprite uv, the texel the GPU's NEAREST
// lookup takes.
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "reference/world_triangles.h"
#include "scene/scene.h"

namespace hatchlight::reference {

class SpriteCutOuts {
 public:
  SpriteCutOuts() = default;
  // For the triangles of `triangles` (collect_world_triangles of the same scene).
  SpriteCutOuts(const scene::Scene& scene, const WorldTriangles& triangles);

  // Whether a hit on `triangle` at these barycentric weights is on an opaque texel (always,
  // for anything that is not a picture sprite).
  bool opaque(std::uint32_t triangle, const glm::vec3& barycentric) const;
  bool empty() const { return cut_.empty(); }

 private:
  struct CutTriangle {
    glm::vec2 uv[3];  // the corners' sprite uv
    std::shared_ptr<const scene::Picture> picture;
  };
  std::vector<std::int32_t> cut_of_triangle_;  // -1: not cut
  std::vector<CutTriangle> cut_;
};

}  // namespace hatchlight::reference
