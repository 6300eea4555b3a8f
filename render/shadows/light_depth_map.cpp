#include "shadows/light_depth_map.h"

namespace hatchlight::shadows {

namespace {
gl::Program caster_depth_program(bool sprites) {
  return gl::Program::from_files("shadow_depth.vert", "shadow_depth.frag",
                                 sprites ? "#define SPRITES 1\n" : "#define SPRITES 0\n");
}
}  // namespace

CasterDepthPrograms::CasterDepthPrograms() : opaque_(caster_depth_program(false)) {}

const gl::Program& CasterDepthPrograms::sprites() {
  if (!sprites_) sprites_.emplace(caster_depth_program(true));
  return *sprites_;
}

LightDepthMap::LightDepthMap() = default;

void LightDepthMap::ensure_size(int size_texels) {
  if (size_texels == size_texels_) return;
  depth_texture_ = gl::Texture::create();
  glBindTexture(GL_TEXTURE_2D, depth_texture_.get());
  glTexStorage2D(GL_TEXTURE_2D, 1, GL_DEPTH_COMPONENT24, size_texels, size_texels);
  glBindTexture(GL_TEXTURE_2D, 0);
  depth_framebuffer_ = gl::Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, depth_framebuffer_.get());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth_texture_.get(),
                         0);
  GLenum none = GL_NONE;
  glDrawBuffers(1, &none);
  glReadBuffer(GL_NONE);
  size_texels_ = size_texels;
}

void LightDepthMap::render(const view::FrameView& view, const LightFrustum& frustum,
                           int size_texels) {
  if (size_texels == size_texels_ && view.gpu_scene == drawn_scene_ &&
      frustum.view_projection == drawn_view_projection_) {
    return;
  }
  ensure_size(size_texels);
  // A view without a scene (a test's bare GPU scene) has no closed casters to know of.
  cull_back_faces_.clear();
  if (view.scene != nullptr) {
    const std::vector<OneSidedCaster>& one_sided = one_sided_casters_of(*view.scene);
    cull_back_faces_.assign(one_sided.size(), false);
    for (size_t i = 0; i < one_sided.size(); ++i) {
      cull_back_faces_[i] = may_cull_back_faces(one_sided[i], frustum);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, depth_framebuffer_.get());
  draw_caster_depth(depth_programs_, view, frustum.view_projection, size_texels_,
                    &cull_back_faces_);
  drawn_scene_ = view.gpu_scene;
  drawn_view_projection_ = frustum.view_projection;
}

const std::vector<OneSidedCaster>& LightDepthMap::one_sided_casters_of(const scene::Scene& scene) {
  if (&scene == prepared_scene_ && prepared_one_sided_ != nullptr) return *prepared_one_sided_;
  if (&scene != own_one_sided_scene_) {
    own_one_sided_ = one_sided_casters(scene);
    own_one_sided_scene_ = &scene;
  }
  return own_one_sided_;
}

void draw_caster_depth(CasterDepthPrograms& programs, const view::FrameView& view,
                       const glm::mat4& light_view_projection, int size_texels,
                       const std::vector<bool>* cull_back_faces) {
  // Front and back faces both (open casters, billboards; the bias handles acne), or the
  // light-facing side alone of a closed caster the light is outside of (one_sided_casters.h):
  // the same nearest depth for half the rasterising. The light's projection does not mirror;
  // a mirror's reflection pass may have set clockwise front faces, restored after.
  glViewport(0, 0, size_texels, size_texels);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_STENCIL_TEST);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  GLint front_face = GL_CCW;
  if (cull_back_faces != nullptr) {
    glGetIntegerv(GL_FRONT_FACE, &front_face);
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
  }
  glClear(GL_DEPTH_BUFFER_BIT);
  // The light's matrix is set on a program when this draw first uses it (only the sprites'
  // program where a scene has billboards).
  const gl::Program* in_use = nullptr;
  bool opaque_set = false, sprites_set = false;
  view.gpu_scene->draw(view::DrawSet::Casters, [&](const view::DrawnObject& object) {
    const bool sprite = object.sprite != scene::Sprite::None;
    const gl::Program& wanted = sprite ? programs.sprites() : programs.opaque();
    if (&wanted != in_use) {
      wanted.use();
      in_use = &wanted;
      bool& matrix_set = sprite ? sprites_set : opaque_set;
      if (!matrix_set) wanted.set("u_light_view_projection", light_view_projection);
      matrix_set = true;
    }
    in_use->set("u_model", object.model);
    if (sprite) view::set_sprite_uniforms(*in_use, object);  // billboards cast their alpha
    if (cull_back_faces != nullptr) {
      const bool cull = size_t(object.index) < cull_back_faces->size() &&
                        (*cull_back_faces)[size_t(object.index)];
      if (cull) {
        glEnable(GL_CULL_FACE);
      } else {
        glDisable(GL_CULL_FACE);
      }
    }
  });
  if (cull_back_faces != nullptr) {
    glDisable(GL_CULL_FACE);
    glFrontFace(GLenum(front_face));
  }
}

namespace {
gl::Sampler clamped_sampler(GLenum filter) {
  gl::Sampler sampler = gl::Sampler::create();
  glSamplerParameteri(sampler.get(), GL_TEXTURE_MIN_FILTER, GLint(filter));
  glSamplerParameteri(sampler.get(), GL_TEXTURE_MAG_FILTER, GLint(filter));
  glSamplerParameteri(sampler.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glSamplerParameteri(sampler.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return sampler;
}
}  // namespace

gl::Sampler depth_compare_sampler(GLenum filter) {
  gl::Sampler sampler = clamped_sampler(filter);
  glSamplerParameteri(sampler.get(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glSamplerParameteri(sampler.get(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  return sampler;
}

gl::Sampler raw_depth_sampler() { return clamped_sampler(GL_NEAREST); }

glm::mat4 light_texture_matrix(const LightFrustum& frustum) {
  const glm::mat4 to_texture(0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.0f, 0.0f, 0.5f, 0.0f,
                             0.5f, 0.5f, 0.5f, 1.0f);
  return to_texture * frustum.view_projection;
}

void set_light_lookup_uniforms(const gl::Program& p, const scene::LightPose& light,
                               const LightFrustum& frustum, const DepthBias& bias) {
  p.set("u_light_texture_matrix", light_texture_matrix(frustum));
  const float normal_offset_m = bias.normal_offset_texels * frustum.texel_m_at_unit_distance;
  const float near_m = frustum.near_m, far_m = frustum.far_m;
  if (light.type == scene::LightType::Directional) {
    p.set("u_to_light", -glm::normalize(light.direction));
    p.set("u_normal_offset_m", normal_offset_m);
    p.set("u_depth_to_m", glm::vec3(near_m, far_m, far_m - near_m));
  } else {
    p.set("u_light_position_m", light.position_m);
    p.set("u_normal_offset_per_m", normal_offset_m);
    p.set("u_depth_to_m", glm::vec3(near_m * far_m, far_m, far_m - near_m));
  }
  p.set("u_constant_bias_m", bias.constant_m);
}

void enable_receiver_stencil(const view::ScreenRect& rect) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(rect.x0, rect.y0, rect.width(), rect.height());
  glEnable(GL_STENCIL_TEST);
  glStencilMask(0u);
  const GLuint receiver = view::kStencilPresent | view::kStencilReceiver;
  glStencilFunc(GL_EQUAL, GLint(receiver), receiver);
  glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

view::ScreenRect begin_receiver_pass(const view::FrameView& view, const LightFrustum& frustum) {
  // Shaded only where a shadow can be: inside the screen bounds of the light frustum — every
  // receiver point outside it reads "outside the map", lit — intersected with the receivers'.
  return begin_receiver_pass(
      view, view::intersect(
                view.receiver_rect,
                view::project_to_screen(view::frustum_corners(frustum.view_projection),
                                        view.view_projection, view.width_px, view.height_px)));
}

view::ScreenRect begin_receiver_pass(const view::FrameView& view, const view::ScreenRect& rect) {
  // Cleared to lit; shaded only on receiver pixels (stencil) inside `rect`.
  glBindFramebuffer(GL_FRAMEBUFFER, view.visibility_framebuffer);
  glViewport(0, 0, view.width_px, view.height_px);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(1.0f, 0.0f, 0.0f, 0.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (!rect.empty()) enable_receiver_stencil(rect);
  return rect;
}

void end_receiver_pass() {
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_SCISSOR_TEST);
}

void bind_depth_lookup(const gl::Program& program, GLuint depth_texture, GLuint compare_sampler,
                       GLuint raw_sampler) {
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, depth_texture);
  glBindSampler(0, compare_sampler);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D, depth_texture);
  glBindSampler(1, raw_sampler);
  program.set("u_shadow_compare", 0);
  program.set("u_shadow_depth", 1);
}

}  // namespace hatchlight::shadows
