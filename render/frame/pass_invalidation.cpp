#include "frame/pass_invalidation.h"

namespace hatchlight::frame {

StalePasses& StalePasses::operator|=(const StalePasses& other) {
  gbuffer |= other.gbuffer;
  visibility |= other.visibility;
  shading |= other.shading;
  return *this;
}

StalePasses passes_invalidated_by(const control::ChangeSet& changes) {
  StalePasses stale;
  for (std::string_view key : changes.keys()) {
    if (key == "power") {
      // Nothing is drawn while it is off; the kiosk loop redraws when the display wakes.
      continue;
    } else if (key == "mode" || key == "style") {
      // A style's hatch angles and density are in the G-buffer.
      stale |= StalePasses::all();
    } else if (key.starts_with("light.") || key == "technique" || key.starts_with("shadow.") ||
               key.starts_with("pcf.") || key.starts_with("pcss.") || key.starts_with("area.") ||
               key.starts_with("volume.")) {
      // The light moved or the technique changed: visibility and ink, not the camera's buffers.
      stale.visibility = true;
      stale.shading = true;
    } else {
      // Style, outlines, glow: ink only.
      stale.shading = true;
    }
  }
  return stale;
}

}  // namespace hatchlight::frame
