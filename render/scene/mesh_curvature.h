#pragma once
// The surface's form as a direction field for hatching, pure CPU. Principal curvatures per vertex
// by Rusinkiewicz's estimator ("Estimating curvatures and their derivatives on triangle
// meshes", 2004): each face's second fundamental form fitted to its vertex normals'
// differences along its edges, carried into each vertex's tangent frame and summed with the
// vertex's Voronoi share of the face, then eigen-decomposed. The hatch field follows the
// direction of greatest |curvature| (around a cylinder, as hatching conventionally does); where
// the surface is flat or umbilic (|k1| - |k2| small against the larger of |k1| and the mesh's
// typical curvature: the median |k1| over its area) it
// leans on a stable direction instead (the up axis in the tangent plane, or x near the poles),
// and a few passes of line-field averaging (angles doubled: a direction and its opposite are
// one line) keep strokes from spinning on noise. The averaging reaches by distance, not by
// rings (a neighbour weighs less the further it is, against the mesh's size), and a vertex
// whose own form is clear holds its line against its neighbours: on a coarse mesh (suzanne's
// 967 triangles) four rings span a quarter of the model and blurred its brows and cheeks into
// one another. Adjacency is by vertex index, so a crease's split vertices (mesh_normals.h)
// keep each side's field apart.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh.h"

namespace hatchlight::scene {

struct PrincipalCurvatures {
  // Per vertex: the principal curvature of greatest magnitude (1/m, signed: positive where the
  // surface bends away from its normal, as a sphere with outward normals), the other one, and
  // the unit tangent direction of the first.
  std::vector<float> major_per_m;
  std::vector<float> minor_per_m;
  std::vector<glm::vec3> major_direction;
};

PrincipalCurvatures estimate_principal_curvatures(const Mesh& mesh);

struct HatchFieldOptions {
  glm::vec3 up{0.0f, 1.0f, 0.0f};  // the object's up axis: the fallback runs around it
  int smoothing_passes = 4;
  // A neighbour weighs exp(-d^2 / 2 sigma^2) at distance d, sigma this share of the mesh's
  // bounding radius (0: every neighbour 1): 1.6 of spot's or the teapot's median edges (a
  // neighbour there weighs 0.8), 0.9 of suzanne's (0.5; across its longest edges almost 0).
  float smoothing_sigma_share = 0.06f;
  // A vertex's own line weighs 2 + this x its strength (0 ... 1: how clearly it has a form)
  // against a neighbour's (each face it is in brings two).
  float self_weight_per_strength = 6.0f;
  // Anisotropy (|k1| - |k2|) / max(|k1|, the mesh's typical curvature) below `flat_below`
  // follows the fallback alone, above `anisotropic_above` the principal direction alone.
  float flat_below = 0.15f;
  float anisotropic_above = 0.5f;
};

// Per vertex, a unit tangent: the line strokes should follow (its sign means nothing).
std::vector<glm::vec3> hatch_direction_field(const Mesh& mesh,
                                             const PrincipalCurvatures& curvatures,
                                             const HatchFieldOptions& options = {});

// The fallback alone: the horizontal tangent (around `up`: perpendicular to up and `normal`), x in
// the tangent plane where up is within 30 degrees of the normal.
glm::vec3 fallback_hatch_direction(const glm::vec3& normal, const glm::vec3& up);

// For each triangle's edge k (from corner k to corner k + 1), the triangle across it, or -1
// where the edge is a border, a crease (split vertices) or shared by more than two triangles.
std::vector<std::array<std::int32_t, 3>> triangle_neighbours(const Mesh& mesh);

}  // namespace hatchlight::scene
