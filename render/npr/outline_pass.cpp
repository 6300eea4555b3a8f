#include "npr/outline_pass.h"

#include <cmath>

namespace hatchlight::npr {

OutlinePass::OutlinePass(int width_px, int height_px)
    : edges_(gl::ColourTarget::create(GL_R8, width_px, height_px, GL_NEAREST, "outline edges")),
      find_edges_(gl::Program::from_files("fullscreen.vert", "outline_edges.frag")) {}

GLuint OutlinePass::edges(const view::GBufferInputs& gbuffer, const view::ScreenRect& surface_rect,
                          const OutlineSettings& settings) {
  const int radius_px = int(std::lround(settings.width_px));
  if (radius_px < 1 || surface_rect.empty()) return 0;
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glViewport(0, 0, gbuffer.width_px, gbuffer.height_px);
  if (radius_px != edges_radius_px_) {
    glBindFramebuffer(GL_FRAMEBUFFER, edges_.framebuffer.get());
    glDisable(GL_SCISSOR_TEST);
    const float clear[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_COLOR, 0, clear);
    glEnable(GL_SCISSOR_TEST);
    glScissor(surface_rect.x0, surface_rect.y0, surface_rect.width(), surface_rect.height());
    find_edges_.use();
    view::bind_gbuffer_inputs(find_edges_, gbuffer, 0);
    // Window depth d -> 1/z_view for a perspective camera: (f + n - (2d - 1)(f - n)) / (2fn).
    const float n = settings.near_m, f = settings.far_m;
    find_edges_.set("u_depth_to_inverse_z", glm::vec2(1.0f / n, -(f - n) / (f * n)));
    find_edges_.set("u_depth_edge_ratio", kOutlineDepthEdgeRatio);
    find_edges_.set("u_crease_cos", std::cos(glm::radians(kOutlineCreaseDeg)));
    find_edges_.set("u_radius_px", radius_px);
    fullscreen_.draw();
    edges_radius_px_ = radius_px;
    ++edges_version_;
  }
  return edges_.texture.get();
}

}  // namespace hatchlight::npr
