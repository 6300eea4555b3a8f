#include "shadows/shadow_volume_technique.h"

#include <algorithm>

#include "shadows/near_clip_volume.h"

namespace hatchlight::shadows {
namespace {

// The infinite far plane's depth ends at 1 - ε/2: ε large enough that a point at infinity
// stays in front of the cleared depth (1.0) in a 24-bit buffer.
constexpr float kInfiniteFarEpsilon = 1e-6f;

// The camera's perspective with the far plane moved to infinity ("tweaked" infinite
// projection, Everitt & Kilgard 2002): P33 = ε - 1, P34 = (ε - 2) near. The near distance
// is recovered from the finite projection: P34 / (P33 - 1) = near.
glm::mat4 infinite_far_projection(glm::mat4 projection) {
  const float near_m = projection[3][2] / (projection[2][2] - 1.0f);
  projection[2][2] = kInfiniteFarEpsilon - 1.0f;
  projection[3][2] = (kInfiniteFarEpsilon - 2.0f) * near_m;
  return projection;
}

}  // namespace

ShadowVolumeTechnique::ShadowVolumeTechnique()
    : volume_program_(gl::Program::from_files("shadow_volume.vert", "shadow_volume_empty.frag")),
      visibility_program_(
          gl::Program::from_files("fullscreen.vert", "shadow_volume_visibility.frag")),
      volume_vertices_(gl::Buffer::create()),
      volume_vertex_array_(gl::VertexArray::create()) {
  glBindVertexArray(volume_vertex_array_.get());
  glBindBuffer(GL_ARRAY_BUFFER, volume_vertices_.get());
  glEnableVertexAttribArray(view::kPositionAttribute);
  glVertexAttribPointer(view::kPositionAttribute, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4),
                        nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void ShadowVolumeTechnique::use_preparation(const scene::Scene& scene,
                                            const ScenePreparation& prepared) {
  prepared_scene_ = &scene;
  prepared_casters_ = &prepared.volume_casters;
}

void ShadowVolumeTechnique::ensure_casters(const scene::Scene& scene) {
  if (caster_scene_ == &scene) return;
  if (&scene == prepared_scene_) {
    casters_ = prepared_casters_;
  } else {
    own_casters_ = volume_casters(scene);
    casters_ = &own_casters_;
  }
  caster_scene_ = &scene;
  depth_valid_ = false;  // the pre-pass depth was another scene's
}

void ShadowVolumeTechnique::ensure_targets(const view::FrameView& view) {
  // The colour is the frame's own visibility texture, so the final pass can test this
  // technique's stencil while writing it.
  GLint visibility_texture = 0;
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                        GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &visibility_texture);
  if (GLuint(visibility_texture) == attached_visibility_texture_ && view.width_px == width_px_ &&
      view.height_px == height_px_) {
    return;
  }
  depth_stencil_ = gl::Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, depth_stencil_.get());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, view.width_px, view.height_px);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  framebuffer_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                         GLuint(visibility_texture), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                            depth_stencil_.get());
  attached_visibility_texture_ = GLuint(visibility_texture);
  width_px_ = view.width_px;
  height_px_ = view.height_px;
  depth_valid_ = false;
}

void ShadowVolumeTechnique::render_visibility(const view::FrameView& view,
                                              const ShadowSettings& settings) {
  ensure_casters(*view.scene);
  ensure_targets(view);
  const glm::mat4 view_projection = infinite_far_projection(view.projection) * view.view;

  // Cleared to lit everywhere.
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  glViewport(0, 0, view.width_px, view.height_px);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClearColor(1.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);

  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glStencilMask(0xFFu);
  glClearStencil(0);
  volume_program_.use();
  volume_program_.set("u_view_projection", view_projection);
  if (!depth_valid_ || view_projection != depth_view_projection_ ||
      view.clip_plane != depth_clip_plane_) {
    // Camera depth in the infinite-far projection (the G-buffer's is finite-far).
    glDepthMask(GL_TRUE);
    glClearDepthf(1.0f);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (view::clips(view) && !clipped_depth_program_) {
      clipped_depth_program_ = gl::Program::from_files(
          "shadow_volume.vert", "shadow_volume_empty.frag", "#define CLIP_PLANE 1\n");
    }
    const gl::Program& depth = view::clips(view) ? *clipped_depth_program_ : volume_program_;
    depth.use();
    depth.set("u_view_projection", view_projection);
    if (view::clips(view)) depth.set("u_clip_plane", view.clip_plane);
    view.gpu_scene->draw(view::DrawSet::All, [&](const view::DrawnObject& object) {
      depth.set("u_model", object.model);
    });
    volume_program_.use();
    depth_view_projection_ = view_projection;
    depth_clip_plane_ = view.clip_plane;
    depth_valid_ = true;
  } else {
    glClear(GL_STENCIL_BUFFER_BIT);
  }

  // The volumes of every caster, counted in the stencil: z-pass while the caster is clear of
  // the near-plane clip volume (cheaper: no caps), z-fail with caps otherwise.
  const VolumeCounting counting = settings.volume.counting;
  const glm::vec4 light_world = scene::homogeneous_position(view.light);
  const NearClipVolume near_clip(view.inverse_view_projection, light_world);
  volume_vertex_data_.clear();
  ranges_.clear();
  for (const VolumeCaster& caster : *casters_) {
    // A clip plane (a mirror's reflection) removes casters' surfaces from the pre-pass, so a
    // ray from the eye can leave a volume through a caster that is not there: z-pass counts
    // only what lies in front, z-fail what lies behind the visible point, which is exact.
    const bool zfail = counting == VolumeCounting::ZFail || view::clips(view) ||
                       (counting == VolumeCounting::Auto &&
                        near_clip.may_intersect(caster.centre_m, caster.radius_m));
    const glm::vec4 light_model = glm::inverse(caster.model) * light_world;
    const GLint first = GLint(volume_vertex_data_.size());
    const VolumeMesh& mesh = caster.counted_by(zfail);
    append_shadow_volume({&mesh.adjacency, &mesh.positions, &mesh.indices}, light_model, zfail,
                         weights_, silhouette_, volume_vertex_data_);
    const GLsizei count = GLsizei(volume_vertex_data_.size()) - first;
    if (count > 0) ranges_.push_back({&caster, first, count, zfail});
  }
  const view::ScreenRect& rect = view.receiver_rect;
  if (!ranges_.empty() && !rect.empty()) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(rect.x0, rect.y0, rect.width(), rect.height());
    glBindBuffer(GL_ARRAY_BUFFER, volume_vertices_.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(volume_vertex_data_.size() * sizeof(glm::vec4)),
                 volume_vertex_data_.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDepthMask(GL_FALSE);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFFu);
    glBindVertexArray(volume_vertex_array_.get());
    for (const VolumeRange& range : ranges_) {
      // Two-sided, wrapping: one pass over the volume counts entries against exits in any
      // order, and a count above 255 wraps instead of saturating.
      if (range.zfail) {
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_DECR_WRAP, GL_KEEP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_INCR_WRAP, GL_KEEP);
      } else {
        glStencilOpSeparate(GL_FRONT, GL_KEEP, GL_KEEP, GL_INCR_WRAP);
        glStencilOpSeparate(GL_BACK, GL_KEEP, GL_KEEP, GL_DECR_WRAP);
      }
      volume_program_.set("u_model", range.caster->model);
      glDrawArrays(GL_TRIANGLES, range.first, range.count);
    }
    glBindVertexArray(0);

    // Visibility 0 on receiver pixels whose count is non-zero.
    glDisable(GL_DEPTH_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilMask(0u);
    glStencilFunc(GL_NOTEQUAL, 0, 0xFFu);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    visibility_program_.use();
    view::bind_gbuffer_inputs(visibility_program_, view.gbuffer, 0);
    fullscreen_.draw();
  }
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthMask(GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace hatchlight::shadows
