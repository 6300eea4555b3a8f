#include "shadows/unshadowed_technique.h"

namespace hatchlight::shadows {

void UnshadowedTechnique::render_visibility(const view::FrameView& view, const ShadowSettings&) {
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  glViewport(0, 0, view.width_px, view.height_px);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(1.0f, 0.0f, 0.0f, 0.0f);  // lit, no occluder
  glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace hatchlight::shadows
