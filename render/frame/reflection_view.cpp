#include "frame/reflection_view.h"

#include <bit>

#include "gl/read_pixels.h"
#include "shadows/light_frustum_fit.h"

namespace hatchlight::frame {
namespace {

view::ScreenRect face_on_screen(const scene::MirrorPlane& plane, const glm::mat4& view_projection,
                                int width_px, int height_px) {
  const std::array<glm::vec3, 8> corners = {
      plane.corners_m[0], plane.corners_m[1], plane.corners_m[2], plane.corners_m[3],
      plane.corners_m[0], plane.corners_m[1], plane.corners_m[2], plane.corners_m[3]};
  return view::project_to_screen(corners, view_projection, width_px, height_px);
}

// The view's bounds of `box` on screen, within the mirror's rectangle.
view::ScreenRect within(const scene::Aabb& box, const view::FrameView& view,
                        const view::ScreenRect& mirror_rect) {
  return view::intersect(view::project_box_to_screen(box.min_m, box.max_m, view.view_projection,
                                                     view.width_px, view.height_px),
                         mirror_rect);
}

// The box holding both (an empty box adds nothing).
scene::Aabb grown(scene::Aabb box, const scene::Aabb& other) {
  if (glm::any(glm::greaterThan(other.min_m, other.max_m))) return box;
  box.expand(other.min_m);
  box.expand(other.max_m);
  return box;
}

}  // namespace

std::vector<scene::MirrorPlane> camera_mirror_planes(const scene::Scene& scene) {
  return scene::mirror_planes(scene, scene.camera.eye_m);
}

view::FrameView reflected_view(const view::FrameView& camera_view, const scene::MirrorPlane& plane,
                               float clip_offset_m) {
  view::FrameView view = camera_view;
  view.view = camera_view.view * scene::reflection_matrix(plane.plane);
  view.view_projection = view.projection * view.view;
  view.inverse_view_projection = glm::inverse(view.view_projection);
  view.clip_plane = plane.plane - glm::vec4(0.0f, 0.0f, 0.0f, clip_offset_m);
  return view;
}

ReflectionViews::ReflectionViews(const scene::Scene& scene, std::vector<scene::MirrorPlane> planes,
                                 int width_px, int height_px)
    : receiver_bounds_(scene.bounds(false, true)), surface_bounds_(scene.bounds(true, true)) {
  const float scale_m = glm::length(surface_bounds_.max_m - surface_bounds_.min_m);
  clip_offset_m_ = kMirrorClipOffsetPerSceneScale * (std::isfinite(scale_m) ? scale_m : 1.0f);
  const glm::mat4 view_projection =
      scene.camera.projection(float(width_px) / float(height_px)) * scene.camera.view();
  reflected_receivers_ = scene::Aabb::empty();
  for (const scene::MirrorPlane& plane : planes) {
    planes_.push_back(std::make_unique<Plane>(plane, width_px, height_px));
    planes_.back()->rect = face_on_screen(plane, view_projection, width_px, height_px);
    const glm::mat4 reflected = view_projection * scene::reflection_matrix(plane.plane);
    reflected_receivers_ =
        grown(reflected_receivers_, shadows::receivers_in_view(receiver_bounds_, reflected));
  }
}

scene::Aabb ReflectionViews::receivers_with_reflected(const scene::Aabb& camera_receivers) const {
  return grown(camera_receivers, reflected_receivers_);
}

view::FrameView ReflectionViews::view(std::size_t i, const view::FrameView& camera_view) const {
  const Plane& plane = *planes_[i];
  view::FrameView view = reflected_view(camera_view, plane.plane, clip_offset_m_);
  // The camera's receivers, grown by the mirrors' (the renderer's receivers_with_reflected).
  view.gbuffer = {plane.targets.depth_texture(), plane.targets.gbuffer_texture(),
                  view.inverse_view_projection, view.width_px, view.height_px};
  view.visibility_framebuffer = plane.targets.visibility_framebuffer();
  view.receiver_rect = within(view.receiver_bounds, view, plane.rect);
  return view;
}

void ReflectionViews::for_each_plane(
    const view::FrameView& camera_view,
    const std::function<void(Plane&, const view::FrameView&)>& draw) {
  // The reflection mirrors the winding: the outward faces wind clockwise on screen.
  glFrontFace(GL_CW);
  for (std::size_t i = 0; i < planes_.size(); ++i) {
    if (planes_[i]->rect.empty()) continue;
    draw(*planes_[i], view(i, camera_view));
  }
  glFrontFace(GL_CCW);
}

void ReflectionViews::draw_gbuffers(GBufferPass& pass, const view::GpuScene& scene,
                                    GBufferSettings settings, const view::FrameView& camera_view) {
  for_each_plane(camera_view, [&](Plane& plane, const view::FrameView& view) {
    settings.view_projection = view.view_projection;
    settings.clip_plane = view.clip_plane;
    settings.mask_gbuffer = camera_view.gbuffer.gbuffer_texture;
    settings.mask_object_id = GLuint(plane.plane.object_index + 1);
    // Outside the mirror's rectangle the buffers keep what they held: nothing reads there.
    glEnable(GL_SCISSOR_TEST);
    glScissor(plane.rect.x0, plane.rect.y0, plane.rect.width(), plane.rect.height());
    pass.draw(scene, plane.targets.gbuffer_framebuffer(), view.width_px, view.height_px, settings);
    plane.targets.copy_gbuffer_stencil();
    glDisable(GL_SCISSOR_TEST);
    plane.outlines.invalidate_edges();
  });
}

void ReflectionViews::render_visibility(
    const view::FrameView& camera_view,
    const std::function<void(const view::FrameView&)>& technique) {
  for_each_plane(camera_view, [&](Plane&, const view::FrameView& view) { technique(view); });
}

MirrorCompositeInputs ReflectionViews::composite_inputs(const Plane& plane,
                                                        const view::FrameView& camera_view,
                                                        GLuint reflected_texture,
                                                        GLuint target) const {
  return {camera_view.gbuffer,
          plane.targets.gbuffer_texture(),
          reflected_texture,
          int(plane.plane.object_index) + 1,
          glm::vec3(plane.plane.plane),
          plane.plane.reflect,
          glm::vec3(1.0f),
          plane.rect,
          target};
}

void ReflectionViews::draw_ink(npr::HatchingPass& hatching, const npr::HatchingInputs& camera_ink,
                               const view::FrameView& camera_view, const npr::Style& style,
                               const npr::OutlineSettings* outline) {
  for_each_plane(camera_view, [&](Plane& plane, const view::FrameView& view) {
    npr::HatchingInputs ink = camera_ink;
    ink.gbuffer = view.gbuffer;
    ink.visibility_texture = plane.targets.visibility_texture();
    ink.target_framebuffer = plane.targets.output_framebuffer();
    ink.surface_rect = within(surface_bounds_, view, plane.rect);
    // The reflection's own edges, laid by the hatching as the camera's are.
    ink.outline_edges =
        outline != nullptr ? plane.outlines.edges(view.gbuffer, ink.surface_rect, *outline) : 0;
    ink.outline_edges_version = plane.outlines.edges_version();
    if (outline != nullptr) ink.outline_ink_srgb = outline->ink_srgb;
    hatching.draw(ink, style);
  });
  for (const std::unique_ptr<Plane>& plane : planes_) {
    MirrorCompositeInputs inputs = composite_inputs(
        *plane, camera_view, plane->targets.output_texture(), camera_ink.target_framebuffer);
    inputs.paper_srgb = style.paper_srgb;
    composite_.draw(inputs, MirrorCompositeOutput::Ink);
  }
}

std::vector<float> ReflectionViews::read_visibility(const view::FrameView& camera_view,
                                                    GLuint bits_framebuffer) {
  glBindFramebuffer(GL_FRAMEBUFFER, bits_framebuffer);
  const GLuint background[4] = {std::bit_cast<GLuint>(-1.0f), 0, 0, 0};
  glClearBufferuiv(GL_COLOR, 0, background);
  for (const std::unique_ptr<Plane>& plane : planes_) {
    composite_.draw(composite_inputs(*plane, camera_view, plane->targets.visibility_texture(),
                                     bits_framebuffer),
                    MirrorCompositeOutput::VisibilityBits);
  }
  const std::vector<GLuint> bits =
      gl::read_rgba<GLuint>(bits_framebuffer, camera_view.width_px, camera_view.height_px,
                            GL_RGBA_INTEGER, GL_UNSIGNED_INT);
  std::vector<float> visibility(bits.size() / 4);
  for (std::size_t i = 0; i < visibility.size(); ++i) {
    visibility[i] = std::bit_cast<float>(bits[i * 4]);
  }
  return visibility;
}

}  // namespace hatchlight::frame
