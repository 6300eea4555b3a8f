#pragma once
// The last resort when no shadow technique builds on this GPU: every surface lit. Tone,
// hatching and outlines still read form; only the shadows are missing. Not selectable.
#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

class UnshadowedTechnique final : public ShadowTechnique {
 public:
  std::string_view name() const override { return "none"; }
  void render_visibility(const view::FrameView& view, const ShadowSettings& settings) override;
};

}  // namespace hatchlight::shadows
