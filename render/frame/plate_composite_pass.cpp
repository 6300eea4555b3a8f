#include "frame/plate_composite_pass.h"

#include <algorithm>
#include <cmath>

#include "gl/texture_parameters.h"

namespace hatchlight::frame {
namespace {

uint8_t unorm8(float value) { return uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

PlateCompositePass::PlateCompositePass()
    : program_(gl::Program::from_files("fullscreen.vert", "plate_composite.frag")),
      objects_(gl::clamped_texture(GL_RGBA8, scene::kPlateObjectSlots, 1, GL_NEAREST)) {}

void PlateCompositePass::set_plate(const scene::Plate& plate) {
  if (plate.width_px != width_px_ || plate.height_px != height_px_) {
    picture_ = gl::clamped_texture(GL_RGB8, plate.width_px, plate.height_px, GL_LINEAR);
    real_shadow_ = gl::clamped_texture(GL_R8, plate.width_px, plate.height_px, GL_LINEAR);
    width_px_ = plate.width_px;
    height_px_ = plate.height_px;
  }
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glBindTexture(GL_TEXTURE_2D, picture_.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_px_, height_px_, GL_RGB, GL_UNSIGNED_BYTE,
                  plate.rgb.data());
  glBindTexture(GL_TEXTURE_2D, real_shadow_.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_px_, height_px_, GL_RED, GL_UNSIGNED_BYTE,
                  plate.real_shadow.data());
  std::vector<uint8_t> objects(size_t(scene::kPlateObjectSlots) * 4);
  for (int id = 0; id < scene::kPlateObjectSlots; ++id) {
    for (int c = 0; c < 3; ++c) objects[size_t(id * 4 + c)] = unorm8(plate.rho_rgb[size_t(id)][c]);
    objects[size_t(id * 4 + 3)] = id == 0 || plate.real[size_t(id)] ? 255 : 0;  // id 0: background
  }
  glBindTexture(GL_TEXTURE_2D, objects_.get());
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, scene::kPlateObjectSlots, 1, GL_RGBA, GL_UNSIGNED_BYTE,
                  objects.data());
  glBindTexture(GL_TEXTURE_2D, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

void PlateCompositePass::draw(const view::GBufferInputs& gbuffer, GLuint visibility_texture,
                              GLuint target_framebuffer) {
  glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer);
  glViewport(0, 0, gbuffer.width_px, gbuffer.height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  const gl::Program& p = program_;
  p.use();
  const GLuint textures[] = {gbuffer.gbuffer_texture, visibility_texture, picture_.get(),
                             real_shadow_.get(), objects_.get()};
  const char* names[] = {"u_gbuffer", "u_visibility", "u_plate", "u_real_shadow", "u_objects"};
  for (int unit = 0; unit < 5; ++unit) {
    glActiveTexture(GLenum(GL_TEXTURE0 + unit));
    glBindTexture(GL_TEXTURE_2D, textures[unit]);
    p.set(names[unit], unit);
  }
  p.set("u_viewport_px", glm::vec2(float(gbuffer.width_px), float(gbuffer.height_px)));
  fullscreen_.draw();
  glActiveTexture(GL_TEXTURE0);
}

}  // namespace hatchlight::frame
