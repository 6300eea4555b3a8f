#pragma once
// Billboards: sprites on a quad turned towards the camera, alpha-tested to their shape
// (shaders/sprite_alpha.glsl), hatched like any surface and casting shadows through their
// alpha in the light's depth map. The scene's camera is fixed, so each quad is turned once,
// at load, and is plain geometry from then on: every pass draws it as it is, and its shadow
// is cast by the quad the camera sees. Trade-off: shadow volumes and planar shadows take
// the whole quad (they have no alpha); map, pcf, pcss and area cast the sprite's shape.
#include <string_view>

#include <glm/glm.hpp>

#include "scene/mesh.h"

namespace hatchlight::scene {

struct Camera;

// Screen: parallel to the image plane (a sign, a cloud). Axis: turned only about its up axis
// (cylindrical: trees, figures stay upright).
enum class BillboardFacing { Screen, Axis };

// Sprite shapes, alpha 1 inside (sprite_alpha.glsl); Card is opaque (no alpha test); Picture:
// a PNG's alpha (`sprite = "PATH.png"`, picture_file.h).
enum class Sprite { None = 0, Tree = 1, Figure = 2, Card = 3, Picture = 4 };

struct BillboardParams {
  BillboardFacing facing = BillboardFacing::Axis;
  glm::vec3 axis{0.0f, 1.0f, 0.0f};  // up, for Axis
  float width_m = 1.0f;
  float height_m = 2.0f;
  float strokes_per_m = kDefaultStrokesPerM;
};

// The quad's unit right, up and normal (normal towards the camera). For Axis, when the camera
// looks along the axis (no direction about it faces the camera) the normal is the camera's
// screen-up made perpendicular to the axis: the quad is seen edge-on, finite and the same
// every frame, never a normalised zero vector.
struct BillboardBasis {
  glm::vec3 right;
  glm::vec3 up;
  glm::vec3 normal;
};
BillboardBasis billboard_basis(const BillboardParams& params, const Camera& camera,
                               const glm::vec3& foot_m);

// The quad in object space, its foot (bottom middle) at the origin; hatch uv = sprite uv x
// (width, height) x strokes_per_m, so sprite uv = hatch uv / sprite_hatch_per_uv(params).
Mesh make_billboard(const BillboardParams& params, const BillboardBasis& basis);
inline constexpr MeshSize kBillboardMeshSize{4, 2};  // what make_billboard makes: one quad
glm::vec2 sprite_hatch_per_uv(const BillboardParams& params);

bool parse_sprite(std::string_view name, Sprite& sprite);

}  // namespace hatchlight::scene
