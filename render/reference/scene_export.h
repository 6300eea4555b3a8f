#pragma once
// The view as outside tools read it (`hatchlight export`): the triangles as Wavefront OBJ and
// the camera and light as JSON. Pixel (i, j), j = 0 at the top row, has its centre at
// NDC x = (i + ½)/W·2 − 1, y = 1 − (j + ½)/H·2 in `proj · view`.
#include <string>

#include "reference/scene_view.h"

namespace hatchlight::reference {

// Every triangle of every object that casts or receives shadows, in world space: `v` and `f`
// lines only, one vertex block per object (vertices as the mesh has them, not welded across
// objects), 1-based indices.
std::string encode_scene_obj(const scene::Scene& scene);

// {"width", "height", "view": [16], "proj": [16] (column-major, as glm stores them),
//  "light": {"type", "position", "direction", "radius"}}.
// type: "point" or "directional" as the scene says, except that a point light with
// light.radius > 0 is "area": a disc of that radius at position, facing direction (towards
// the orbit centre). A directional light keeps its type; its radius is then that of a disc at
// light.distance (position's distance from the orbit centre), i.e. an angular radius of
// atan(radius / distance). position: where the light is (directional: the orbit point the
// controls put it at); direction: unit, from the light towards the scene.
std::string encode_view_json(const SceneView& view);

}  // namespace hatchlight::reference
