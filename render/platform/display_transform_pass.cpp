#include "platform/display_transform_pass.h"

namespace hatchlight::platform {

DisplayTransformPass::DisplayTransformPass(const DisplayTransform& transform, PixelSize output)
    : program_(gl::Program::from_files("fullscreen.vert", "display_transform.frag")),
      turn_(output_to_picture(transform)),
      output_(output),
      picture_(picture_size(output, transform)) {}

void DisplayTransformPass::draw(GLuint picture_texture, GLuint target_framebuffer) const {
  glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer);
  glViewport(0, 0, output_.width_px, output_.height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_BLEND);
  program_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, picture_texture);
  program_.set("u_picture", 0);
  // glm is column-major: the columns are (xx, yx) and (xy, yy).
  program_.set("u_output_to_picture",
               glm::mat2(float(turn_.xx), float(turn_.yx), float(turn_.xy), float(turn_.yy)));
  program_.set("u_output_px", glm::vec2(float(output_.width_px), float(output_.height_px)));
  program_.set("u_picture_px", glm::vec2(float(picture_.width_px), float(picture_.height_px)));
  fullscreen_.draw();
  glBindTexture(GL_TEXTURE_2D, 0);
}

}  // namespace hatchlight::platform
