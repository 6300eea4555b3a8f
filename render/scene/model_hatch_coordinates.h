#pragma once
// Hatch coordinates for a model, which has none of its own (generated shapes carry analytic
// ones, procedural.h), made so the tonal art map's strokes (along +u) follow the surface's form:
// a direction field from the principal curvatures (mesh_curvature.h), then charts grown as in
// "lapped textures" (Praun et al. 2000, without the blending). From a seed triangle, a chart
// takes its neighbours breadth first, each unfolded across the shared edge into the chart's
// plane (isometric: the triangle's own lengths). A triangle stays out where the field, unfolded,
// turns more than kMaxFieldTurnDeg from the seed's, where a vertex the chart already placed would
// land elsewhere (beyond a small share of the edge), or across a crease (split vertices) or
// border. The chart's u axis is then its triangles' mean field (area weighted), turned no
// further than keeps every triangle within kMaxFieldTurnDeg of u: on a coarse mesh's small
// charts the seed's own field is a poor sample of theirs. So within a chart strokes are
// continuous, evenly spaced in world units and along the form; a chart's border is a seam, its
// vertices split.
// A chart's coordinates are the projection of the positions themselves (from the mesh's origin)
// onto its plane's (u, v), the seed's included: started at 0 at each seed, every chart showed the
// same part of the tonal art map's tile and a model's tone bins that part's mean (suzanne.obj's
// worst 10 % bin 0.038 from its tone); projected, the charts land where their places on the model
// fall and together cover the tile (measured over 8 constant shifts of all charts, the worst bin of
// the six shared meshes 0.032 at most; a per-chart R2 sequence offset instead 0.035; seed origins,
// 5 shifts, 0.053). The origin is a constant per chart: continuity and spacing inside it are
// untouched. Coordinates are metres x strokes_per_m (no stretching), as the box projection's that
// this replaced were on the plane each triangle was projected to. A seam costs no tonal-art-map
// level: the G-buffer's derivatives are each triangle's own (a 2x2 quad is one primitive's), so its
// uv jump never enters them (tests/render/model_hatching_test.cpp holds it).
#include <cstddef>

#include <glm/glm.hpp>

#include "scene/mesh.h"

namespace hatchlight::scene {

inline constexpr float kMaxFieldTurnDeg = 12.0f;
// A vertex reached again within this share of its triangle's shortest edge keeps its place.
inline constexpr float kVertexMismatchShare = 0.05f;

struct HatchChartReport {
  std::size_t charts = 0;
  std::size_t triangles = 0;
  double seam_length_m = 0.0;  // edges between two charts (creases and borders not counted)
  double surface_m2 = 0.0;
};

// Sets every vertex's hatch_uv (the mesh's own space; `up`: the object's up axis, the field's
// fallback where the surface is flat or umbilic), splitting vertices on chart borders.
HatchChartReport assign_hatch_coordinates(Mesh& mesh, float strokes_per_m,
                                          const glm::vec3& up = {0.0f, 1.0f, 0.0f});

// The way a triangle's strokes run: d position / d u at constant v (metres per stroke unit),
// from its hatch coordinates; 0 where they are degenerate.
glm::vec3 hatch_u_direction(const Vertex& a, const Vertex& b, const Vertex& c);

}  // namespace hatchlight::scene
