#include "frame/renderer.h"

#include <algorithm>
#include <bit>
#include <stdexcept>

#include <glm/gtc/matrix_transform.hpp>
#include <spdlog/spdlog.h>

#include "control/util/monotonic_clock.h"
#include "control/technique_names.h"
#include "gl/pipeline_state.h"
#include "gl/program.h"
#include "gl/read_pixels.h"
#include "scene/model_detail.h"
#include "scene/procedural.h"
#include "shadows/light_frustum_fit.h"
#include "shadows/technique_registry.h"

namespace hatchlight::frame {
namespace {

// The warm-up compiles each technique's programs; it draws with maps and a view this small, so
// the techniques a visitor never picks hold no frame-sized targets (about 14 MB at 1280x720
// with 768-texel maps).
constexpr int kWarmUpViewPx = 64;
constexpr int kWarmUpMapSizeTexels = 64;

// G-buffer ids (index + 1) of the objects marked glow = true.
std::vector<int> glowing_object_ids(const scene::Scene& scene) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].glow) ids.push_back(int(i) + 1);
  }
  return ids;
}

// The world box of the glowing objects; none where a glowing billboard turns to face the
// camera, so that its mesh's box does not bound it (the whole screen may glow).
std::optional<scene::Aabb> glowing_bounds(const scene::Scene& scene) {
  scene::Aabb box = scene::Aabb::empty();
  for (const scene::SceneObject& object : scene.objects) {
    if (!object.glow) continue;
    if (object.sprite != scene::Sprite::None) return std::nullopt;
    const scene::Aabb world =
        scene::transform_bounds({object.mesh.bounds_min(), object.mesh.bounds_max()}, object.model);
    box.expand(world.min_m);
    box.expand(world.max_m);
  }
  return box;
}

std::vector<npr::TamUpload> tonal_art_maps(const std::vector<npr::Style>& styles) {
  std::vector<npr::TamUpload> maps;
  for (const npr::Style& style : styles) {
    maps.push_back(npr::tam_upload(npr::generate_tonal_art_map(npr::tonal_art_map_params(style))));
  }
  return maps;
}

// The warm-up's stand-in for a scene seen by `camera`: a coarse sphere (a caster) over a
// square (a receiver) around its target, a tenth of the camera's distance across, so it is in
// view and every technique's passes draw it.
scene::Scene warm_up_stand_in(const scene::Camera& camera) {
  const float size_m = 0.1f * std::max(glm::distance(camera.eye_m, camera.target_m), 1e-3f);
  const glm::mat4 at_target = glm::translate(glm::mat4(1.0f), camera.target_m);
  scene::Scene stand_in;
  stand_in.camera = camera;
  scene::SceneObject square;
  square.mesh = scene::make_plane({.size_x_m = size_m, .size_z_m = size_m, .divisions = 1});
  square.model = at_target;
  square.casts_shadow = false;
  scene::SceneObject sphere;
  sphere.mesh = scene::make_sphere({.radius_m = 0.2f * size_m, .segments_around = 8, .rings = 4});
  sphere.model = glm::translate(at_target, glm::vec3(0.0f, 0.4f * size_m, 0.0f));
  sphere.receives_shadow = false;
  stand_in.objects.push_back(std::move(square));
  stand_in.objects.push_back(std::move(sphere));
  return stand_in;
}

// The scene with its models fitted to this render size (scene/model_detail.h), unless its load
// did that already; the techniques' part made from the unfitted meshes is then made again.
scene::Scene fitted_to_view(scene::Scene scene, int width_px, int height_px,
                            PreparedScene& prepared) {
  if (scene.detail_px == glm::ivec2(width_px, height_px)) return scene;
  if (std::any_of(scene.objects.begin(), scene.objects.end(),
                  [](const scene::SceneObject& object) { return object.imported.has_value(); })) {
    prepared.techniques.reset();
  }
  scene::fit_models_to_view(scene, width_px, height_px);
  return scene;
}

}  // namespace

PreparedScene prepare_scene(const scene::Scene& scene, const std::vector<npr::Style>& styles) {
  return {tonal_art_maps(styles), shadows::prepare_scene(scene)};
}

Renderer::Renderer(scene::Scene scene, int width_px, int height_px, std::vector<npr::Style> styles)
    : Renderer(std::move(scene), width_px, height_px, styles, {tonal_art_maps(styles), {}}) {}

Renderer::Renderer(scene::Scene scene, int width_px, int height_px, std::vector<npr::Style> styles,
                   PreparedScene prepared)
    : scene_(fitted_to_view(std::move(scene), width_px, height_px, prepared)),
      technique_preparation_(std::move(prepared.techniques)),
      styles_(std::move(styles)),
      targets_(width_px, height_px),
      gpu_scene_(scene_),
      warm_up_scene_(warm_up_stand_in(scene_.camera)),
      warm_up_gpu_scene_(warm_up_scene_),
      hatching_pass_(scene_.projector, scene_.environment, scene_.light.type),
      outline_pass_(width_px, height_px),
      glow_pass_(width_px, height_px, glowing_object_ids(scene_)),
      caster_bounds_(scene_.bounds(true, false)),
      receiver_bounds_(shadows::receivers_in_view(
          scene_.bounds(false, true),
          scene_.camera.projection(float(width_px) / float(height_px)) * scene_.camera.view())),
      surface_bounds_(scene_.bounds(true, true)),
      glowing_bounds_(glowing_bounds(scene_)) {
  if (styles_.empty()) throw std::invalid_argument("Renderer: no style");
  // The scene file refuses more; a scene built in code is held to the same G-buffer ids.
  if (scene_.objects.size() > scene::kMaxSceneObjects) {
    throw std::invalid_argument("Renderer: more than " + std::to_string(scene::kMaxSceneObjects) +
                                " objects (the G-buffer's object id is 8 bits)");
  }
  if (prepared.tonal_art_maps.size() != styles_.size()) {
    throw std::invalid_argument("Renderer: one tonal art map per style");
  }
  for (npr::TamUpload& map : prepared.tonal_art_maps) {
    tonal_art_maps_.emplace_back(map);
    map = {};  // the driver has its copy: 11 MB a 1024-texel map, freed before the next is sent
  }
  if (std::vector<scene::MirrorPlane> planes = camera_mirror_planes(scene_); !planes.empty()) {
    reflections_.emplace(scene_, std::move(planes), width_px, height_px);
    receiver_bounds_ = reflections_->receivers_with_reflected(receiver_bounds_);
  }
}

bool Renderer::select_style(std::string_view name) {
  for (std::size_t i = 0; i < styles_.size(); ++i) {
    if (styles_[i].name != name || i == style_index_) continue;
    style_index_ = i;
    return true;
  }
  return false;  // the same style, or one this renderer was not given (kept the last)
}

shadows::ShadowTechnique& Renderer::technique_for(std::string_view requested) {
  std::string_view name = requested;
  while (unavailable_.contains(name)) name = shadows::simpler_technique(name);
  // Created on first use and kept: switching back never recompiles.
  if (auto found = techniques_.find(name); found != techniques_.end()) return *found->second;
  std::unique_ptr<shadows::ShadowTechnique> technique;
  try {
    technique = shadows::create_technique(name);
  } catch (const gl::ShaderError& error) {
    mark_unavailable(name, error.what());
    return technique_for(name);
  }
  if (technique == nullptr) {
    mark_unavailable(name, "not in this build");
    return technique_for(name);
  }
  if (technique_preparation_) technique->use_preparation(scene_, *technique_preparation_);
  return *techniques_.emplace(std::string(name), std::move(technique)).first->second;
}

void Renderer::mark_unavailable(std::string_view name, const std::string& why) {
  std::string reason = why.substr(0, why.find_last_not_of(" \n") + 1);
  std::replace(reason.begin(), reason.end(), '\n', ' ');
  spdlog::error("technique '{}' is unavailable: {}; showing '{}' instead", name, reason,
                shadows::simpler_technique(name));
  unavailable_.emplace(std::string(name), std::move(reason));
  if (auto built = techniques_.find(name); built != techniques_.end()) techniques_.erase(built);
}

shadows::ShadowTechnique& Renderer::render_visibility(const view::FrameView& view,
                                                      const shadows::ShadowSettings& settings,
                                                      std::string_view requested) {
  for (;;) {
    shadows::ShadowTechnique& technique = technique_for(requested);
    try {
      // May compile a variant first (e.g. a tap count).
      technique.render_visibility(view, settings);
      return technique;
    } catch (const gl::ShaderError& error) {
      mark_unavailable(technique.name(), error.what());
      gl::reset_pipeline_state();
    }
  }
}

view::FrameView Renderer::frame_view(const scene::LightControls& light) const {
  view::FrameView view;
  view.width_px = targets_.width_px();
  view.height_px = targets_.height_px();
  view.view = scene_.camera.view();
  view.projection = scene_.camera.projection(float(view.width_px) / float(view.height_px));
  view.view_projection = view.projection * view.view;
  view.inverse_view_projection = glm::inverse(view.view_projection);
  view.light = scene::light_pose(scene_.light, light);
  view.scene = &scene_;
  view.caster_bounds = caster_bounds_;
  view.receiver_bounds = receiver_bounds_;
  view.gpu_scene = &gpu_scene_;
  view.gbuffer = {targets_.depth_texture(), targets_.gbuffer_texture(),
                  view.inverse_view_projection, view.width_px, view.height_px};
  view.visibility_framebuffer = targets_.visibility_framebuffer();
  view.receiver_rect =
      view::project_box_to_screen(receiver_bounds_.min_m, receiver_bounds_.max_m,
                                  view.view_projection, view.width_px, view.height_px);
  return view;
}

void Renderer::warm_up_techniques(const control::ControlState& controls) {
  while (!warm_up_next_technique(controls)) {
  }
}

view::FrameView Renderer::warm_up_view(const scene::LightControls& light) const {
  view::FrameView view = frame_view(light);
  // A corner of the frame: what a technique sizes to the view (the volume's depth-stencil, the
  // area light's count target) is made small here and at the frame's size when first drawn.
  view.width_px = std::min(view.width_px, kWarmUpViewPx);
  view.height_px = std::min(view.height_px, kWarmUpViewPx);
  view.gbuffer.width_px = view.width_px;
  view.gbuffer.height_px = view.height_px;
  view.scene = &warm_up_scene_;
  view.gpu_scene = &warm_up_gpu_scene_;
  view.caster_bounds = warm_up_scene_.bounds(true, false);
  view.receiver_bounds = warm_up_scene_.bounds(false, true);
  view.receiver_rect =
      view::project_box_to_screen(view.receiver_bounds.min_m, view.receiver_bounds.max_m,
                                  view.view_projection, view.width_px, view.height_px);
  return view;
}

// The techniques read the G-buffer as it is (whatever was drawn last, or nothing yet): what
// they write is redrawn by the next render().
bool Renderer::warm_up_next_technique(const control::ControlState& controls) {
  const std::vector<std::string_view>& names = shadows::technique_names();
  if (!technique_preparation_) {
    // A renderer not given one (the kiosk's first scene) makes it here, before its first frame,
    // so a first switch to the volume technique never builds edge adjacency in a frame.
    technique_preparation_ = shadows::prepare_scene(scene_);
    for (auto& [name, technique] : techniques_) {
      technique->use_preparation(scene_, *technique_preparation_);
    }
  }
  // The first step also links the ink a still camera's first light move draws.
  if (techniques_warmed_ == 0) hatching_pass_.link_ink_cache_variant(scene_.light.type);
  if (techniques_warmed_ < names.size()) {
    FrameSettings settings = resolve_frame_settings(controls);
    // The programs do not depend on the map's size; the maps are made at theirs when first drawn.
    settings.shadow.map.map_size_texels = kWarmUpMapSizeTexels;
    render_visibility(warm_up_view(settings.light), settings.shadow, names[techniques_warmed_++]);
  }
  stale_.visibility = true;
  stale_.shading = true;
  return techniques_warmed_ == names.size();
}

void Renderer::set_auto_choice(AutoChoice choice) {
  auto_choice_ = std::move(choice);
  stale_.visibility = true;
  stale_.shading = true;
}

FrameSettings Renderer::resolve_auto(const control::ControlState& controls) const {
  FrameSettings settings = resolve_frame_settings(controls);
  if (settings.technique != control::kAutoTechnique) return settings;
  const control::Update& choice =
      settings.light.radius_m > 0.0 ? auto_choice_.soft_light : auto_choice_.hard_light;
  control::Update update = choice;
  if (update.empty()) update.push_back({"technique", std::string(control::kPcfTechnique)});
  control::ControlState chosen = controls;
  if (control::Result<control::ChangeSet> applied = chosen.apply(update); !applied) {
    // The choice was validated when it was made; a vocabulary change since is a bug.
    throw std::logic_error("technique=auto: " + applied.error().message);
  }
  return resolve_frame_settings(chosen);
}

PassesRun Renderer::render(const control::ControlState& controls) {
  PassesRun ran;
  if (!stale_.any()) return ran;
  const FrameSettings frame_settings = resolve_auto(controls);
  uint64_t mark_ns = 0;
  auto lap_ms = [&] {
    if (!pass_timing_) return 0.0;
    glFinish();
    uint64_t now = control::monotonic_ns();
    double ms = double(now - mark_ns) / 1e6;
    mark_ns = now;
    return ms;
  };
  lap_ms();
  // Hatch angles and density are in the G-buffer.
  if (select_style(frame_settings.ink.style_name)) stale_.gbuffer = true;
  view::FrameView view = frame_view(frame_settings.light);
  if (stale_.gbuffer) {
    const npr::TonalArtMapParams tam = npr::tonal_art_map_params(style());
    GBufferSettings settings{view.view_projection,
                             style().light_hatch_angle_deg,
                             style().shadow_hatch_angle_deg,
                             style().hatch_density * npr::tiles_per_hatch_unit(tam),
                             tam.size_texels,
                             tonal_art_maps_[style_index_].level_count()};
    gbuffer_pass_.draw(gpu_scene_, targets_.gbuffer_framebuffer(), view.width_px, view.height_px,
                       settings);
    targets_.copy_gbuffer_stencil();
    if (reflections_) reflections_->draw_gbuffers(gbuffer_pass_, gpu_scene_, settings, view);
    outline_pass_.invalidate_edges();
    glow_pass_.invalidate();
    hatching_pass_.invalidate_ink_cache();
    ran.gbuffer = true;
    ran.gbuffer_ms = lap_ms();
  }
  if (stale_.visibility || stale_.gbuffer) {
    active_technique_ = std::string(
        render_visibility(view, frame_settings.shadow, frame_settings.technique).name());
    if (reflections_) {
      reflections_->render_visibility(view, [&](const view::FrameView& reflection) {
        render_visibility(reflection, frame_settings.shadow, frame_settings.technique);
      });
    }
    ran.visibility = true;
    ran.visibility_ms = lap_ms();
  }
  npr::HatchingInputs ink = hatching_inputs(view, targets_.output_framebuffer());
  const npr::OutlineSettings outline{
      frame_settings.ink.outline_width_px * style().outline_width_scale, scene_.camera.near_m,
      scene_.camera.far_m, style().ink_srgb};
  if (frame_settings.ink.outline_enabled) {
    // Laid by the hatching itself (one fetch there, not a blended pass of its own).
    ink.outline_edges = outline_pass_.edges(view.gbuffer, ink.surface_rect, outline);
    ink.outline_edges_version = outline_pass_.edges_version();
    ink.outline_ink_srgb = outline.ink_srgb;
  }
  hatching_pass_.draw(ink, style());
  if (reflections_) {
    reflections_->draw_ink(hatching_pass_, ink, view, style(),
                           frame_settings.ink.outline_enabled ? &outline : nullptr);
  }
  // The plate after the outlines (no ink lines drawn round the approximate real geometry) and
  // before the glow (a halo shines over the photo too).
  if (frame_settings.mode == FrameMode::Mixed) draw_plate(view);
  if (frame_settings.ink.glow_enabled) {
    // The pixels the glowing objects can cover.
    const view::ScreenRect glowing_rect =
        glowing_bounds_
            ? view::project_box_to_screen(glowing_bounds_->min_m, glowing_bounds_->max_m,
                                          view.view_projection, view.width_px, view.height_px)
            : view::full_screen(view.width_px, view.height_px);
    glow_pass_.draw(view.gbuffer, ink.target_framebuffer, style().glow_srgb, glowing_rect);
  }
  ran.shading = true;
  ran.shading_ms = lap_ms();
  stale_ = {};
  return ran;
}

void Renderer::set_plate(const scene::Plate& plate) {
  if (!plate_pass_) plate_pass_.emplace();
  plate_pass_->set_plate(plate);
  stale_.shading = true;
}

void Renderer::draw_plate(const view::FrameView& view) {
  if (plate_pass_) {
    plate_pass_->draw(view.gbuffer, targets_.visibility_texture(), targets_.output_framebuffer());
  } else if (!said_no_plate_) {
    spdlog::warn("mode=mixed: no camera plate yet ({}); showing the hatched scene",
                 scene_.plate ? "waiting for its first frame" : "the scene has no [mixed] table");
    said_no_plate_ = true;
  }
}

npr::HatchingInputs Renderer::hatching_inputs(const view::FrameView& view,
                                              GLuint target_framebuffer) const {
  return {view.gbuffer,
          view.light,
          targets_.visibility_texture(),
          target_framebuffer,
          view::project_box_to_screen(surface_bounds_.min_m, surface_bounds_.max_m,
                                      view.view_projection, view.width_px, view.height_px),
          &tonal_art_maps_[style_index_]};
}

std::vector<uint8_t> Renderer::read_output_rgba() const {
  return gl::read_rgba<uint8_t>(targets_.output_framebuffer(), width_px(), height_px(), GL_RGBA,
                                GL_UNSIGNED_BYTE);
}

std::vector<std::uint32_t> Renderer::read_gbuffer_flags() const {
  const std::vector<GLuint> gbuffer = gl::read_rgba<GLuint>(
      targets_.gbuffer_framebuffer(), width_px(), height_px(), GL_RGBA_INTEGER, GL_UNSIGNED_INT);
  std::vector<std::uint32_t> flags(gbuffer.size() / 4);
  for (size_t i = 0; i < flags.size(); ++i) flags[i] = gbuffer[i * 4 + 3];
  return flags;
}

// shaders/gbuffer_layout.glsl, w: the level in bits 0-7 (1/32 steps), the object id in bits
// 8-15, present in bit 17.
constexpr std::uint32_t kGBufferPresentBit = 0x20000u;
constexpr float kGBufferLodSteps = 32.0f;

std::vector<int> Renderer::read_object_ids() const {
  std::vector<std::uint32_t> flags = read_gbuffer_flags();
  std::vector<int> ids(flags.size());
  for (size_t i = 0; i < flags.size(); ++i) {
    ids[i] = (flags[i] & kGBufferPresentBit) == 0 ? 0 : int((flags[i] >> 8) & 0xFFu);
  }
  return ids;
}

std::vector<float> Renderer::read_hatch_lods() const {
  std::vector<std::uint32_t> flags = read_gbuffer_flags();
  std::vector<float> lods(flags.size());
  for (size_t i = 0; i < flags.size(); ++i) {
    lods[i] =
        (flags[i] & kGBufferPresentBit) == 0 ? -1.0f : float(flags[i] & 0xFFu) / kGBufferLodSteps;
  }
  return lods;
}

std::vector<float> Renderer::read_visibility() const {
  const size_t count = size_t(width_px()) * size_t(height_px());
  // Presence is the G-buffer's (techniques shade only receivers that can be in shadow and
  // leave the rest cleared to lit).
  const std::vector<int> ids = read_object_ids();
  const std::vector<uint8_t> texels = gl::read_rgba<uint8_t>(
      targets_.visibility_framebuffer(), width_px(), height_px(), GL_RGBA, GL_UNSIGNED_BYTE);
  std::vector<float> visibility(count);
  for (size_t i = 0; i < count; ++i) {
    visibility[i] = ids[i] != 0 ? float(texels[i * 4]) / 255.0f : -1.0f;
  }
  return visibility;
}

std::vector<float> Renderer::read_tone_target(const control::ControlState& controls) {
  const size_t count = size_t(width_px()) * size_t(height_px());
  const view::FrameView view = frame_view(resolve_frame_settings(controls).light);
  hatching_pass_.draw(hatching_inputs(view, targets_.tone_target_framebuffer()), style(),
                      npr::HatchingOutput::ToneTarget);
  const std::vector<GLuint> bits =
      gl::read_rgba<GLuint>(targets_.tone_target_framebuffer(), width_px(), height_px(),
                            GL_RGBA_INTEGER, GL_UNSIGNED_INT);
  const std::vector<int> ids = read_object_ids();
  std::vector<float> tone(count);
  for (size_t i = 0; i < count; ++i) {
    tone[i] = ids[i] != 0 ? std::bit_cast<float>(bits[i * 4]) : -1.0f;
  }
  return tone;
}

std::vector<float> Renderer::read_reflection_visibility(const control::ControlState& controls) {
  if (!reflections_) return std::vector<float>(size_t(width_px()) * size_t(height_px()), -1.0f);
  return reflections_->read_visibility(frame_view(resolve_frame_settings(controls).light),
                                       targets_.tone_target_framebuffer());
}

}  // namespace hatchlight::frame
