#pragma once
// Meshes generated from parameters, so the default exhibit needs no mesh files.
#include <array>
#include <cstddef>
#include <span>

#include "scene/mesh.h"

namespace hatchlight::scene {

struct TrefoilParams {
  float knot_scale_m = 0.45f;  // the curve (sin t + 2 sin 2t, ...) spans about ±3 units
  float tube_radius_m = 0.32f;
  int segments_along = 360;  // rings along the curve
  int segments_around = 24;  // vertices per ring
  float strokes_per_m = kDefaultStrokesPerM;
};

struct DiscParams {
  float radius_m = 4.0f;
  int segments_around = 96;
  int rings = 8;
  float strokes_per_m = kDefaultStrokesPerM;
};

struct SphereParams {
  float radius_m = 1.0f;
  int segments_around = 48;
  int rings = 24;
  float strokes_per_m = kDefaultStrokesPerM;
};

struct PlaneParams {
  float size_x_m = 10.0f;
  float size_z_m = 10.0f;
  int divisions = 8;
  float strokes_per_m = kDefaultStrokesPerM;
};

struct BoxParams {
  glm::vec3 size_m{1.0f, 1.0f, 1.0f};  // edge lengths along x, y, z
  float strokes_per_m = kDefaultStrokesPerM;
};

// An axis-aligned box centred at the origin: four vertices a face with the face's normal, so edges
// stay sharp; strokes run along each face's first axis.
Mesh make_box(const BoxParams& params);

// A UV sphere centred at the origin; strokes run along the parallels.
Mesh make_sphere(const SphereParams& params);

// A rectangle in the xz-plane facing +y, centred at the origin; strokes run along x.
Mesh make_plane(const PlaneParams& params);

// A tube along the trefoil knot, framed by parallel transport so it does not twist;
// strokes run along the tube. Seam vertices are duplicated so hatch_uv tiles exactly.
Mesh make_trefoil_knot(const TrefoilParams& params);

// Triangles as given (indices into vertices_m), each flat-shaded with its own three vertices;
// strokes run in the triangle's dominant plane. A zero-area triangle gets the normal +y (any
// finite one: it covers no pixel). Shadow techniques weld by position where they need
// adjacency.
Mesh make_triangle_mesh(std::span<const glm::vec3> vertices_m,
                        std::span<const std::array<uint32_t, 3>> triangles, float strokes_per_m);

// A flat disc in the xz-plane facing +y, centred at the origin; strokes run along x.
Mesh make_disc(const DiscParams& params);

// The size of what each make_* above makes from these parameters, without making it.
MeshSize mesh_size(const BoxParams& params);
MeshSize mesh_size(const SphereParams& params);
MeshSize mesh_size(const PlaneParams& params);
MeshSize mesh_size(const TrefoilParams& params);
MeshSize mesh_size(const DiscParams& params);
MeshSize triangle_mesh_size(std::size_t triangle_count);

}  // namespace hatchlight::scene
