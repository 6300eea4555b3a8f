#pragma once
// What the shadow-map family (map, pcf, pcss, area) shares: the casters' depth rendered from
// a fitted light frustum, the constants the visibility shaders need to look a surface point up
// in it (shaders/light_depth_lookup.glsl), and the receiver-only full-screen pass set-up.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "view/frame_view.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "shadows/light_frustum_fit.h"
#include "shadows/one_sided_casters.h"

namespace hatchlight::shadows {

// The casters' depth programs (shadow_depth.vert + .frag): `opaque` for every caster that is
// not a billboard, `sprites` with the billboards' alpha test, compiled when a billboard is
// first drawn (most scenes have none).
class CasterDepthPrograms {
 public:
  CasterDepthPrograms();
  const gl::Program& opaque() const { return opaque_; }
  const gl::Program& sprites();
  bool sprites_compiled() const { return sprites_.has_value(); }

 private:
  gl::Program opaque_;
  std::optional<gl::Program> sprites_;
};

class LightDepthMap {
 public:
  LightDepthMap();
  // Fits nothing: renders every caster of `view` through `frustum` into a square depth map
  // of `size_texels` (re-allocated only when the size changes). The map is kept while the
  // scene, the frustum and the size are those it was drawn with (meshes do not move): a
  // mirror's reflection, fitted to the same bounds, reuses the camera's.
  void render(const view::FrameView& view, const LightFrustum& frustum, int size_texels);
  // `scene`'s casters that may be drawn one-sided (ScenePreparation::one_sided_casters; both
  // outlive this map); a scene not given here has its own made when first drawn.
  void use_one_sided_casters(const scene::Scene& scene,
                             const std::vector<OneSidedCaster>& casters) {
    prepared_scene_ = &scene;
    prepared_one_sided_ = &casters;
  }
  GLuint texture() const { return depth_texture_.get(); }
  int size_texels() const { return size_texels_; }
  bool sprites_compiled() const { return depth_programs_.sprites_compiled(); }

 private:
  void ensure_size(int size_texels);
  const std::vector<OneSidedCaster>& one_sided_casters_of(const scene::Scene& scene);

  CasterDepthPrograms depth_programs_;
  gl::Texture depth_texture_;
  gl::Framebuffer depth_framebuffer_;
  int size_texels_ = 0;
  const view::GpuScene* drawn_scene_ = nullptr;  // what the map holds
  glm::mat4 drawn_view_projection_{0.0f};
  const scene::Scene* prepared_scene_ = nullptr;
  const std::vector<OneSidedCaster>* prepared_one_sided_ = nullptr;
  const scene::Scene* own_one_sided_scene_ = nullptr;  // any other (the warm-up's stand-in)
  std::vector<OneSidedCaster> own_one_sided_;
  std::vector<bool> cull_back_faces_;  // by object index, for the frustum being drawn
};

// Draws every caster of `view` into the bound framebuffer's depth (cleared first) through
// `light_view_projection`, on a square viewport of `size_texels`: both sides of each, or only
// its light-facing side where `cull_back_faces` (by object index) says so.
void draw_caster_depth(CasterDepthPrograms& programs, const view::FrameView& view,
                       const glm::mat4& light_view_projection, int size_texels,
                       const std::vector<bool>* cull_back_faces = nullptr);

// Binds `depth_texture` on units 0 (through `compare_sampler`, as u_shadow_compare) and 1
// (through `raw_sampler`, as u_shadow_depth) for a program that reads both; the samplers stay
// bound until the caller unbinds units 0 and 1.
void bind_depth_lookup(const gl::Program& program, GLuint depth_texture, GLuint compare_sampler,
                       GLuint raw_sampler);

// World-unit bias of a lookup: a constant step towards the light plus a normal offset of a
// few texels (texel size at the point's distance), grown with the slope.
struct DepthBias {
  float constant_m = 0.01f;
  float normal_offset_texels = 1.5f;
};

// Sets the lookup uniforms of a program that includes light_depth_lookup.glsl:
// u_light_texture_matrix, the bias and u_depth_to_m for `light` seen through `frustum`.
void set_light_lookup_uniforms(const gl::Program& program, const scene::LightPose& light,
                               const LightFrustum& frustum, const DepthBias& bias);

// Clears the visibility target to lit and returns the screen rectangle where a shadow in
// `frustum` can fall on a receiver (empty: nothing to shade). When not empty, leaves scissor
// and the receiver stencil test enabled for the pass; end_receiver_pass() restores them.
view::ScreenRect begin_receiver_pass(const view::FrameView& view, const LightFrustum& frustum);
// The same for a given rectangle (a cube map's shadows can fall on any receiver).
view::ScreenRect begin_receiver_pass(const view::FrameView& view, const view::ScreenRect& rect);
void end_receiver_pass();

// Scissor to `rect` and stencil-test for receiver pixels (the G-buffer's bits), on whatever
// framebuffer is bound.
void enable_receiver_stencil(const view::ScreenRect& rect);

// Samplers of the depth map: hardware depth compare (LEQUAL; `filter` GL_LINEAR = 2×2 PCF in
// one tap, GL_NEAREST = one hard test), and the raw depth (NEAREST) for blocker depths.
gl::Sampler depth_compare_sampler(GLenum filter);
gl::Sampler raw_depth_sampler();

// NDC -> [0, 1] in x, y and depth: folded into the light's matrix so a shader's lookup
// coordinate is clip.xyz / clip.w directly.
glm::mat4 light_texture_matrix(const LightFrustum& frustum);

}  // namespace hatchlight::shadows
