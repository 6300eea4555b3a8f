#pragma once
// A flat face of a mirror (an object with `reflect` > 0) in the object's own space: its front
// normal and the four corners that bound it. Plain data: scene.h holds it per object, and
// mirror_planes.h turns it into world planes.
#include <array>

#include <glm/glm.hpp>

namespace hatchlight::scene {

struct MirrorFace {
  glm::vec3 normal{0.0f, 1.0f, 0.0f};  // unit, the reflecting side
  std::array<glm::vec3, 4> corners_m{};
};

}  // namespace hatchlight::scene
