#pragma once
// Mixed reality's camera plate as the renderer composites it: the picture, where real
// shadows already fall (no virtual shadow darkens those twice), and per object how a shadow
// darkens its real surface. Made on the CPU (mr::PlateCompositor) from a camera frame; pure data.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace hatchlight::scene {

// One slot per G-buffer object id: 0 (no surface) and scene::kMaxSceneObjects objects.
inline constexpr int kPlateObjectSlots = int(kMaxSceneObjects) + 1;

struct Plate {
  int width_px = 0;
  int height_px = 0;
  std::vector<uint8_t> rgb;          // sRGB-encoded, rows top to bottom, 3 bytes a pixel
  std::vector<uint8_t> real_shadow;  // 255 real shadow … 0 lit (soft border), same rows
  // Per object id: ρ (R, G, B; shadow over lit, ≤ 1) for a real object; unused for virtual ones.
  std::array<glm::vec3, kPlateObjectSlots> rho_rgb{};
  std::array<bool, kPlateObjectSlots> real{};  // the id is a real object's (shown as plate)
};

}  // namespace hatchlight::scene
