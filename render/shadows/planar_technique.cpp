#include "shadows/planar_technique.h"

#include "shadows/planar_receivers.h"

namespace hatchlight::shadows {
namespace {

// A mesh is flat when every vertex lies this close to one plane (fraction of its size).
constexpr float kPlanarToleranceFraction = 1e-5f;
// The visibility stencil's bit for "this receiver pixel is already shadowed" (the
// G-buffer's bits are the low ones, frame_view.h). Every other stencil test masks it out, so
// it is cleared only where this pass tests it, before the pass: Mesa clears a masked stencil
// by drawing a read-modify-write quad (1280x720 on llvmpipe: 1.0-1.3 ms of CPU before the
// casters' draw, 2.7-3.1 ms after it), and the clear that followed the pass was never read.
constexpr GLuint kShadowedStencilBit = 0x80u;

void clear_shadowed_bit(const view::ScreenRect& rect) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x0, rect.y0, rect.width(), rect.height());
  glStencilMask(kShadowedStencilBit);
  glClearStencil(0);
  glClear(GL_STENCIL_BUFFER_BIT);  // only the masked bit, only inside `rect`
}

}  // namespace

PlanarTechnique::PlanarTechnique()
    : point_program_(gl::Program::from_files("planar_caster.vert", "planar_shadow.frag",
                                             "#define DIRECTIONAL_LIGHT 0\n")),
      directional_program_(gl::Program::from_files("planar_caster.vert", "planar_shadow.frag",
                                                   "#define DIRECTIONAL_LIGHT 1\n")) {}

void PlanarTechnique::ensure_receivers(const scene::Scene& scene) {
  if (receiver_scene_ == &scene) return;
  receivers_.clear();
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const scene::SceneObject& object = scene.objects[i];
    if (!object.receives_shadow) continue;
    if (std::optional<glm::vec4> plane =
            mesh_plane(object.mesh, object.model, kPlanarToleranceFraction)) {
      receivers_.push_back({int(i), *plane});
    }
  }
  receiver_scene_ = &scene;
}

void PlanarTechnique::render_visibility(const view::FrameView& view, const ShadowSettings&) {
  ensure_receivers(*view.scene);
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  glViewport(0, 0, view.width_px, view.height_px);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // a projection can flip a triangle's winding
  glClearColor(1.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  const view::ScreenRect& rect = view.receiver_rect;
  if (receivers_.empty() || rect.empty()) return;
  clear_shadowed_bit(rect);  // leaves the scissor on `rect` for the casters' draws

  const bool directional = view.light.type == scene::LightType::Directional;
  const gl::Program& p = directional ? directional_program_ : point_program_;
  p.use();
  view::bind_gbuffer_inputs(p, view.gbuffer, 0);
  p.set("u_view_projection", view.view_projection);
  p.set("u_inverse_occluder_range_m", 1.0f / view::kOccluderRangeM);
  if (!directional) p.set("u_light_position_m", view.light.position_m);
  glEnable(GL_STENCIL_TEST);
  // Receiver pixels not yet shadowed pass, and become shadowed: each is shaded once.
  const GLuint receiver = view::kStencilPresent | view::kStencilReceiver;
  glStencilFunc(GL_EQUAL, GLint(receiver), receiver | kShadowedStencilBit);
  glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
  glStencilMask(kShadowedStencilBit);

  const glm::vec4 light = scene::homogeneous_position(view.light);
  for (const Receiver& receiver_plane : receivers_) {
    const float light_height = glm::dot(receiver_plane.plane, light);
    if (!(light_height > 0.0f)) continue;  // light on or below the plane: w <= 0 throughout
    p.set("u_shadow_projection", planar_projection(receiver_plane.plane, light));
    p.set("u_plane", receiver_plane.plane);
    p.set("u_light_height_m", light_height);
    p.set("u_receiver_id", GLuint(receiver_plane.object_index + 1));
    // Every caster, the receiver too if it casts: what lies on or behind the plane is
    // discarded per fragment by its height, so no caster needs sorting out here.
    view.gpu_scene->draw(view::DrawSet::Casters,
                         [&](const view::DrawnObject& object) { p.set("u_model", object.model); });
  }
  glDisable(GL_SCISSOR_TEST);
  glStencilMask(0u);
  glDisable(GL_STENCIL_TEST);
}

}  // namespace hatchlight::shadows
