#pragma once
// What technique `planar` needs to know of the scene's geometry: which receivers are flat
// (their plane) and the matrix that flattens casters onto a plane from a light (Blinn 1988,
// "Me and my (fake) shadow"). Pure CPU (glm, scene meshes): no GL.
#include <optional>

#include <glm/glm.hpp>

#include "scene/mesh.h"

namespace hatchlight::shadows {

// The world-space plane (n, d) with n·p + d = 0 and n unit, towards the side the mesh's
// triangles face (their counter-clockwise side), if every vertex of `mesh` under `model`
// lies within `tolerance_fraction` of its bounding-box diagonal from one plane; none for
// curved or degenerate meshes.
std::optional<glm::vec4> mesh_plane(const scene::Mesh& mesh, const glm::mat4& model,
                                    float tolerance_fraction);

// Projects homogeneous points onto `plane` along rays from `light` ((position, 1) point or
// (direction towards the light, 0) directional): M = (P·L) I − L Pᵀ. The image of a point x
// (w = 1) has w = P·L − P·x for a point light: positive for points between the plane and
// the light, zero or negative at or beyond the light's height (no shadow from there).
glm::mat4 planar_projection(const glm::vec4& plane, const glm::vec4& light);

}  // namespace hatchlight::shadows
