#include "frame/mirror_composite_pass.h"

#include <cmath>

#include "npr/style.h"

namespace hatchlight::frame {
namespace {

// A face pixel's G-buffer normal (octahedral, 16-bit) is within a fraction of a degree of its
// plane's; a box's next face is 90° off.
constexpr float kMinFaceNormalCos = 0.999f;

}  // namespace

MirrorCompositePass::MirrorCompositePass()
    : ink_program_(gl::Program::from_files("fullscreen.vert", "mirror_composite.frag",
                                           "#define VISIBILITY_OUTPUT 0\n")),
      visibility_program_(gl::Program::from_files("fullscreen.vert", "mirror_composite.frag",
                                                  "#define VISIBILITY_OUTPUT 1\n")) {}

void MirrorCompositePass::draw(const MirrorCompositeInputs& inputs, MirrorCompositeOutput output) {
  if (inputs.mirror_rect.empty()) return;
  const bool ink = output == MirrorCompositeOutput::Ink;
  const gl::Program& p = ink ? ink_program_ : visibility_program_;
  glBindFramebuffer(GL_FRAMEBUFFER, inputs.target_framebuffer);
  glViewport(0, 0, inputs.camera_gbuffer.width_px, inputs.camera_gbuffer.height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_SCISSOR_TEST);
  const view::ScreenRect& r = inputs.mirror_rect;
  glScissor(r.x0, r.y0, r.width(), r.height());
  if (ink) {
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_COLOR, GL_ZERO);  // destination × source: ink over ink
  }
  p.use();
  const GLuint textures[] = {inputs.camera_gbuffer.gbuffer_texture,
                             inputs.reflected_gbuffer_texture, inputs.reflected_texture};
  const char* names[] = {"u_gbuffer", "u_reflected_gbuffer", "u_reflected"};
  for (int unit = 0; unit < 3; ++unit) {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, textures[unit]);
    p.set(names[unit], unit);
  }
  p.set("u_mirror_id", GLuint(inputs.mirror_object_id));
  p.set("u_mirror_normal", inputs.mirror_normal);
  p.set("u_min_normal_cos", kMinFaceNormalCos);
  p.set("u_reflect", inputs.reflect);
  p.set("u_paper_linear", glm::max(npr::srgb_to_linear(inputs.paper_srgb), glm::vec3(1e-3f)));
  fullscreen_.draw();
  glDisable(GL_BLEND);
  glDisable(GL_SCISSOR_TEST);
  glActiveTexture(GL_TEXTURE0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace hatchlight::frame
