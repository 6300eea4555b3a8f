#pragma once
// Smooth vertex normals that keep a model's sharp edges: triangles meeting at a vertex share its
// normal when they are joined through edges whose dihedral angle is below the crease angle; a
// vertex on a crease is split, one copy per smooth side (a CAD part's edges stay sharp, a
// scanned surface stays smooth). Pure CPU.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh.h"

namespace hatchlight::scene {

// Between the faces of a smooth scan (a few degrees) and a machined edge (60-90 degrees);
// fandisk's shallowest crease is about 45 degrees.
inline constexpr float kDefaultCreaseAngleDeg = 40.0f;

// Vertices with normals (corner-angle weighted), hatch_uv left at 0; `indices` are triangles
// over `positions`, none degenerate (mesh_repair.h).
Mesh smooth_normals(const std::vector<glm::vec3>& positions,
                    const std::vector<std::uint32_t>& indices, float crease_angle_deg);

}  // namespace hatchlight::scene
