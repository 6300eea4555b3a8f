#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "control/assignment.h"
#include "scene/light_shape.h"
#include "scene/billboard.h"
#include "scene/environment.h"
#include "scene/mesh.h"
#include "scene/mirror_face.h"
#include "scene/model_summary.h"
#include "scene/projector.h"

namespace hatchlight::scene {

// A scene file is wrong: the message names file, line and field.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Camera {
  glm::vec3 eye_m{0.0f, 4.0f, 8.0f};
  glm::vec3 target_m{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_y_deg = 40.0f;
  float near_m = 0.1f;
  float far_m = 60.0f;

  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;
};

// A spot is a point light whose light is limited to a cone round its aim (the orbit centre);
// it shadows like a point light, and outside the cone nothing is lit.
enum class LightType { Point, Spot, Directional };

// Where the light is comes from the controls (azimuth, elevation, distance); the scene
// says what kind of light it is and which point it orbits.
struct LightRig {
  LightType type = LightType::Point;
  glm::vec3 orbit_centre_m{0.0f};
  float spot_cone_deg = 60.0f;  // spot: the cone's full apex angle, (0, 120]
  // The light's shape when it has a size (light.radius > 0: pcss, area): a disc of that radius,
  // or a rectangle that radius in half-width and area_aspect times narrower in height.
  AreaShape area_shape = AreaShape::Disc;
  float area_aspect = 1.0f;  // rectangle: width / height
};

struct LightPose {
  LightType type = LightType::Point;
  glm::vec3 position_m{0.0f};              // point light
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // towards the scene (directional; spot: its aim), unit
  float spot_half_angle_deg = 180.0f;      // spot: half the cone; others light every way
  AreaShape area_shape = AreaShape::Disc;  // as LightRig
  float area_aspect = 1.0f;
};

// (position, 1) or (direction towards the light, 0), world space: the light as a point of
// projective space, as shadow projection and volume extrusion use it.
glm::vec4 homogeneous_position(const LightPose& light);

// azimuth about +y from +z towards +x, elevation above the xz-plane.
LightPose light_pose(const LightRig& rig, float azimuth_deg, float elevation_deg, float distance_m);

// The light as the controls set it (light.azimuth, .elevation, .distance, .radius), typed:
// scene_controls.h resolves it from a control state. Doubles, as the controls hold them (the
// attract mode drifts the azimuth from it); what draws narrows them to float.
struct LightControls {
  double azimuth_deg = 0.0;
  double elevation_deg = 0.0;
  double distance_m = 0.0;
  double radius_m = 0.0;  // 0: a point, hard shadows
};
LightPose light_pose(const LightRig& rig, const LightControls& controls);

struct SceneObject {
  std::string name;
  Mesh mesh;
  glm::mat4 model{1.0f};
  bool casts_shadow = true;
  bool receives_shadow = true;
  // Mixed reality: an approximation of a real thing the camera sees (the table, a box on it).
  // Never inked: the camera plate shows it; it receives virtual shadows (darkening the plate
  // by its material's ρ), and shadows virtual objects as a caster.
  bool real = false;
  std::string material = {};  // real objects of one material share ρ; default: the object's name
  bool glow = false;          // haloed when the glow.enabled control is on
  Sprite sprite = Sprite::None;  // a billboard's shape (alpha-tested), else None
  std::shared_ptr<const Picture> sprite_picture =
      {};  // Sprite::Picture: its alpha (picture_file.h)
  glm::vec2 sprite_hatch_per_uv{1.0f};
  // A mirror (`reflect` > 0; planes, discs, boxes): the share of the scene mirrored in its faces
  // that its ink shows (scene/mirror_planes.h), and those faces in the object's own space.
  float reflect = 0.0f;
  std::vector<MirrorFace> mirror_faces = {};
  // A model's (model_object.h): closed, manifold, holes; unknown for generated shapes.
  MeshTopology topology = {};
  std::optional<ModelSummary> imported = {};  // from a model file: its path and what was repaired
  // A model fitted to the view (model_detail.h): `mesh` is then the drawn, simplified one,
  // `caster_mesh` the coarser one its shadow is cast from (null: `mesh` casts), and
  // `loaded_triangles` the file's count (0: `mesh` is as loaded).
  std::shared_ptr<const Mesh> caster_mesh = {};
  std::uint64_t loaded_triangles = 0;
};

// Mixed reality's camera plate: where its frames come from.
struct PlateSource {
  // The live camera (libcamera's first) at this size in pixels; the renderer owns it then, so
  // the input daemon must not also use it for the flashlight.
  std::optional<glm::ivec2> camera;
  std::string path;                    // else: a video file or image sequence ("shots/%04d.png")
  std::optional<double> frames_per_s;  // the file's own rate when absent
  bool loop = true;
};

// The most objects a scene holds: the G-buffer stores a pixel's object as an 8-bit id, object
// i as i + 1 and 0 for no surface (shaders/gbuffer_layout.glsl); glow and the mixed-reality
// plate look objects up by it.
inline constexpr std::size_t kMaxSceneObjects = 255;

struct Scene {
  std::string name;
  std::string source_path;
  Camera camera;
  LightRig light;
  std::vector<SceneObject> objects;
  std::optional<Projector> projector;  // [projector]: a slide projector, if the scene has one
  control::Update initial_controls;    // from the file's [controls] table, validated
  std::optional<PlateSource> plate;    // the [mixed] table: what mode=mixed composites over
  // [environment]: light from a probe, if the scene has one
  std::optional<Environment> environment;

  // The render size its models were fitted to (model_detail.h); none: drawn as loaded.
  std::optional<glm::ivec2> detail_px;

  Aabb bounds(bool casters, bool receivers) const;  // world space, objects matching either flag
};

// Parses a scene file. Throws SceneError "FILE:LINE: FIELD: message".
Scene load_scene_file(const std::string& path);

// `name_or_path`: a file path (ends in .toml, or starts with / or .), or a name looked up as
// scenes/NAME.toml in the config directories (HATCHLIGHT_CONFIG_DIR, the build's source config/,
// /etc/hatchlight, /usr/share/hatchlight).
std::string resolve_scene_path(const std::string& name_or_path);
// The first of HATCHLIGHT_CONFIG_DIR, the build's source config/, /etc/hatchlight and
// /usr/share/hatchlight that holds relative_path ("styles.toml"), or none.
std::optional<std::string> find_config_file(const std::string& relative_path);
// Where find_config_file looks, in order ("/a, /b or /c"), for error messages.
std::string config_search_text();

}  // namespace hatchlight::scene
