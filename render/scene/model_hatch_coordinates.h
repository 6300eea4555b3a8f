#pragma once
// Hatch coordinates for a model, which has none of its own (generated shapes carry analytic
// ones, procedural.h). For now a box projection in world units: each triangle takes the two axes
// of the plane its normal points least along (as inline triangles do), and a vertex whose
// triangles chose different planes is split, so each triangle's strokes are straight and evenly
// spaced and the seams lie where the plane changes. A curvature-following direction field is
// later work: it replaces this file alone.
#include "scene/mesh.h"

namespace hatchlight::scene {

// Sets every vertex's hatch_uv to its position (metres, the mesh's own space) × strokes_per_m on
// its triangle's plane, splitting vertices as above.
void assign_box_hatch_coordinates(Mesh& mesh, float strokes_per_m);

}  // namespace hatchlight::scene
