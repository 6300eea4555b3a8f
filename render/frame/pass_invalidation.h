#pragma once
// Which passes a change invalidates. Pure: the renderer asks this and re-runs only those.
#include "control/control_state.h"

namespace hatchlight::frame {

struct StalePasses {
  bool gbuffer = false;     // camera depth and normals
  bool visibility = false;  // the shadow technique's output
  bool shading = false;     // ink, outlines, post
  bool any() const { return gbuffer || visibility || shading; }
  StalePasses& operator|=(const StalePasses& other);
  static StalePasses all() { return {true, true, true}; }
};

StalePasses passes_invalidated_by(const control::ChangeSet& changes);

}  // namespace hatchlight::frame
