#pragma once
// The controls, resolved once a frame into the typed settings each layer reads, with their
// units (as Filament hands its shadow maps a ShadowOptions): the shadow techniques get
// shadows::ShadowSettings, the ink npr::InkSettings, the light pose scene::LightControls.
// No layer below the frame looks a control key up: a key's name and type are known here, in
// render/control/ and, for the light's keys, in scene::resolve_light_controls, which the
// CPU-only reference shares.
#include <string>

#include "control/control_state.h"
#include "npr/ink_settings.h"
#include "scene/scene.h"
#include "shadows/shadow_settings.h"

namespace hatchlight::frame {

// mode: the hatched scene, or mixed reality over the camera plate.
enum class FrameMode { Normal, Mixed };

struct FrameSettings {
  std::string technique;  // one of control::kTechniqueNames
  FrameMode mode = FrameMode::Normal;
  scene::LightControls light;
  shadows::ShadowSettings shadow;
  npr::InkSettings ink;
};

// Every vocabulary key has a value in a control state, so this cannot fail; a key renamed in
// the vocabulary but not here throws std::logic_error (a programming error).
FrameSettings resolve_frame_settings(const control::ControlState& controls);

}  // namespace hatchlight::frame
