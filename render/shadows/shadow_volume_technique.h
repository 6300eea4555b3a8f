#pragma once
// Technique `volume` — stencil shadow volumes (Crow 1977; Heidmann 1991; Everitt & Kilgard
// 2002; Kim et al. 2008 for open and non-manifold meshes).
//
// Trade-offs: exact, pixel-sharp hard shadows from point and directional lights on every
// receiver, self-shadowing included, with no resolution, bias or frustum to tune. Costs: a
// silhouette search on the CPU per caster per light move (edge adjacency built once at
// load), a camera depth pre-pass with the technique's infinite-far projection (only when
// the camera moves), and stencil fill proportional to the volumes' screen area — large for
// finely tessellated casters near the light and for many overlapping volumes. z-pass is used
// per caster while its bounding sphere is clear of the near-plane clip volume, z-fail with
// caps otherwise (`volume.mode=auto|zpass|zfail`). Fails or degrades: hard edges only (no
// penumbra; `light.radius` is ignored); faceted silhouettes on coarse meshes (the shadow
// of the polygon mesh, not of the smooth shading); a pixel inside a multiple of 256 volumes
// at once reads lit (8-bit wrapping count); occluder distance is not known (G = 0), so the
// shadow hatch does not thin away from the occluder as it does under map, pcf and planar.
// Open meshes (including a tube whose seam does not close) are counted as two-sided
// per-triangle prisms: correct, at up to twice the side fill of a closed mesh.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "control/technique_names.h"
#include "gl/fullscreen_triangle.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "shadows/scene_preparation.h"
#include "shadows/shadow_technique.h"
#include "shadows/shadow_volume_casters.h"
#include "shadows/shadow_volume_geometry.h"

namespace hatchlight::shadows {

class ShadowVolumeTechnique final : public ShadowTechnique {
 public:
  ShadowVolumeTechnique();
  std::string_view name() const override { return control::kVolumeTechnique; }
  void render_visibility(const view::FrameView& view, const ShadowSettings& settings) override;
  void use_preparation(const scene::Scene& scene, const ScenePreparation& prepared) override;

 private:
  void ensure_casters(const scene::Scene& scene);
  void ensure_targets(const view::FrameView& view);
  // A caster's run of the frame's volume vertices.
  struct VolumeRange {
    const VolumeCaster* caster;
    GLint first;
    GLsizei count;
    bool zfail;
  };

  gl::Program volume_program_;
  gl::Program visibility_program_;
  // A view with a clip plane (a mirror's reflection): the pre-pass stores no depth behind it.
  // Made for the first such view.
  std::optional<gl::Program> clipped_depth_program_;
  glm::vec4 depth_clip_plane_{0.0f};
  gl::FullscreenTriangle fullscreen_;
  gl::Renderbuffer depth_stencil_;
  gl::Framebuffer framebuffer_;
  GLuint attached_visibility_texture_ = 0;
  int width_px_ = 0, height_px_ = 0;
  // The pre-pass depth is kept while the camera is still.
  glm::mat4 depth_view_projection_{0.0f};
  bool depth_valid_ = false;
  gl::Buffer volume_vertices_;
  gl::VertexArray volume_vertex_array_;
  const scene::Scene* caster_scene_ = nullptr;
  const std::vector<VolumeCaster>* casters_ = nullptr;  // caster_scene_'s
  std::vector<VolumeCaster> own_casters_;               // made here for a scene not prepared
  const scene::Scene* prepared_scene_ = nullptr;
  const std::vector<VolumeCaster>* prepared_casters_ = nullptr;
  // Scratch kept between frames (no allocation per light move).
  std::vector<int8_t> weights_;
  std::vector<SilhouetteEdge> silhouette_;
  std::vector<glm::vec4> volume_vertex_data_;
  std::vector<VolumeRange> ranges_;
};

}  // namespace hatchlight::shadows
