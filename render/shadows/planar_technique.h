#pragma once
// Technique `planar` — projected planar shadows (Blinn 1988): each caster is flattened onto
// each flat receiver's plane from the light and drawn there in shadow.
//
// Trade-offs: the cheapest hard shadow — no shadow map, no volumes, no per-pixel light
// lookups: casters' triangles drawn once per flat receiver, shading only the pixels under
// their projection; exact and pixel-sharp on the plane for point and directional lights.
// Handles only flat receivers (meshes found planar at load: plane, disc); curved receivers,
// and so the casters themselves (no self-shadowing), stay lit. A stencil bit marks each
// receiver pixel once shadowed, so overlapping caster triangles never shade it twice, and
// only the receiver's own pixels (its G-buffer object id) are shaded, so nothing falls past
// its edge or onto what stands in front of it. Nothing is drawn from casters (or parts of
// them) behind the plane or at or above the light's height (w ≤ 0), nor for a light below
// the receiver. Costs grow with casters × flat receivers; hard edges only (no penumbra).
#include <vector>

#include <glm/glm.hpp>

#include "control/technique_names.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

class PlanarTechnique final : public ShadowTechnique {
 public:
  PlanarTechnique();
  std::string_view name() const override { return control::kPlanarTechnique; }
  void render_visibility(const view::FrameView& view, const ShadowSettings& settings) override;

  // Flat receivers found in the scene (tests read it).
  size_t planar_receiver_count() const { return receivers_.size(); }

 private:
  struct Receiver {
    int object_index = 0;
    glm::vec4 plane{0.0f};  // world space, unit normal towards its facing side
  };
  void ensure_receivers(const scene::Scene& scene);

  gl::Program point_program_;
  gl::Program directional_program_;
  const scene::Scene* receiver_scene_ = nullptr;
  std::vector<Receiver> receivers_;
};

}  // namespace hatchlight::shadows
