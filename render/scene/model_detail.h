#pragma once
// "Model only what the scene needs": each imported model simplified to the pixels it covers at
// the render size (detail_budget.h), its vertex order made for the GPU's caches, and a coarser
// shadow caster beside it. Done once per scene and render size, off the frame loop (a scene
// load's worker thread, or the Renderer's constructor), and cached beside the prepared model
// (model_detail_cache.h), so the next load at that size reads the result. `hatchlight reference`
// and `export` never call it: they keep the file's full resolution, which the bench measures
// against. Built-in shapes are left as they are (their size is already chosen).
#include <cstdint>
#include <string>

#include "scene/scene.h"

namespace hatchlight::scene {

// Sets scene.detail_px; a scene already fitted to this size is left alone. Then checks the
// scene totals (scene_totals.h) on what is drawn: throws SceneError "SCENE: the scene would
// have ... triangles ..." when the fitted models are still too many.
void fit_models_to_view(Scene& scene, int width_px, int height_px);

struct SceneTriangles {
  std::uint64_t drawn = 0;
  std::uint64_t loaded = 0;  // as the files and shapes had them
};
SceneTriangles scene_triangles(const Scene& scene);
// "DRAWN/LOADED" ("9632/9632"): `hatchlight ctl status`'s and `render`'s triangles field.
std::string triangles_field(const Scene& scene);

}  // namespace hatchlight::scene
