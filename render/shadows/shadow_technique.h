#pragma once
// One shadow technique = one unit behind this interface. Its only output is the
// screen-space visibility texture the hatching reads (docs/architecture.md), so techniques are
// interchangeable at run time and the buffer measured against the reference is the one
// the picture was shaded with.
#include <string_view>

#include "view/frame_view.h"
#include "shadows/shadow_settings.h"

namespace hatchlight::shadows {

struct ScenePreparation;

class ShadowTechnique {
 public:
  virtual ~ShadowTechnique() = default;
  virtual std::string_view name() const = 0;
  // Writes R = visibility (1 lit ... 0 shadowed), G = occluder distance / kOccluderRangeM,
  // A = 1 for every visible surface pixel of view.visibility_framebuffer, as `settings` ask.
  virtual void render_visibility(const view::FrameView& view, const ShadowSettings& settings) = 0;
  // What was made for `scene` off the frame loop (scene_preparation.h), for a technique that
  // would otherwise make its part when it first draws that scene. Both outlive the technique.
  virtual void use_preparation(const scene::Scene& /*scene*/,
                               const ScenePreparation& /*prepared*/) {}
};

}  // namespace hatchlight::shadows
