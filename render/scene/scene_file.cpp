// Scene files (config/scenes/*.toml). Every value is checked; an error names the file,
// the line and the field, and unknown fields are errors too (a typo must not pass silently).
#include <array>
#include <filesystem>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "control/util/toml_reader.h"
#include "control/vocabulary.h"
#include "scene/environment_probe.h"
#include "scene/gobo.h"
#include "scene/mirror_planes.h"
#include "scene/picture_file.h"
#include "scene/model_object.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "scene/scene_totals.h"

namespace hatchlight::scene {
namespace {

using util::Range;
using util::TomlReader;

// The bounds of the fields that more than one table or shape has, each written once.
constexpr float kCoordinateLimitM = 1e6f;  // points, offsets and box sizes: within ±1000 km
constexpr Range<float> kStrokesPerM{1e-6f, 1e4f};
constexpr Range<float> kRadiusM{1e-6f, 1e6f};
// One object's tessellation: the finest sphere, trefoil or disc (1024 around × 512 across) has
// 2^20 triangles, the scene's total (kMaxSceneTriangles), so an object that passes its own
// ranges can always be shown; past them the field is refused.
constexpr Range<int> kSegmentsAround{3, 1024};
constexpr int kMaxSegmentsAcross = 512;  // rings, segments along a trefoil, a plane's divisions
constexpr Range<float> kAspect{0.1f, 10.0f};  // width / height of an area light or a slide
constexpr Range<float> kBillboardSideM{1e-4f, 1e4f};
constexpr Range<float> kPlaneSideM{1e-6f, 1e7f};
constexpr Range<int> kPlateSidePx{16, 4096};
constexpr Range<float> kReflect{0.0f, 1.0f};  // a mirror's share of the reflection in its ink

// A look-at frame (camera, projector) needs an up that is not along its aim.
void require_up_off_aim(const TomlReader& fields, const glm::vec3& aim, const glm::vec3& up,
                        const std::string& aim_name) {
  if (glm::length(glm::cross(aim, up)) <= 1e-6f * glm::length(aim) * glm::length(up)) {
    fields.fail(fields.node("up"), "up", "must not be parallel to " + aim_name);
  }
}

Camera read_camera(const TomlReader& fields) {
  Camera camera;
  fields.vec3("eye_m", kCoordinateLimitM, camera.eye_m);
  fields.vec3("target_m", kCoordinateLimitM, camera.target_m);
  fields.vec3("up", kCoordinateLimitM, camera.up);
  fields.number("fov_y_deg", Range<float>{1.0f, 170.0f}, camera.fov_y_deg);
  fields.number("near_m", Range<float>{1e-5f, 1e5f}, camera.near_m);
  fields.number("far_m", Range<float>{1e-4f, 1e7f}, camera.far_m);
  fields.reject_unknown();
  // A check between two fields fails at the line of the one given (the later, if both are).
  const auto at_either = [&](std::string_view later, std::string_view earlier) {
    const toml::node* node = fields.node(later);
    return node != nullptr ? node : fields.node(earlier);
  };
  if (camera.far_m <= camera.near_m) {
    fields.fail(at_either("far_m", "near_m"), "far_m", "must be greater than near_m");
  }
  if (glm::length(camera.eye_m - camera.target_m) <= 0.0f) {
    fields.fail(at_either("target_m", "eye_m"), "target_m", "must differ from eye_m");
  }
  require_up_off_aim(fields, camera.target_m - camera.eye_m, camera.up,
                     "the view direction (eye_m to target_m)");
  return camera;
}

LightRig read_light(const TomlReader& fields) {
  LightRig rig;
  std::string type = "point";
  fields.text("type", type);
  if (type == "point") {
    rig.type = LightType::Point;
  } else if (type == "spot") {
    rig.type = LightType::Spot;
  } else if (type == "directional") {
    rig.type = LightType::Directional;
  } else {
    fields.fail(fields.node("type"), "type", "expected \"point\", \"spot\" or \"directional\"");
  }
  fields.vec3("orbit_centre_m", kCoordinateLimitM, rig.orbit_centre_m);
  if (rig.type == LightType::Spot)
    fields.number("cone_deg", Range<float>{1.0f, 120.0f}, rig.spot_cone_deg);
  std::string shape = "disc";
  fields.text("area_shape", shape);
  if (shape == "rectangle") {
    rig.area_shape = AreaShape::Rectangle;
    fields.number("area_aspect", kAspect, rig.area_aspect);
  } else if (shape != "disc") {
    fields.fail(fields.node("area_shape"), "area_shape", "expected \"disc\" or \"rectangle\"");
  }
  fields.reject_unknown();
  return rig;
}

// `sprite` or `gobo` naming a PNG file: the picture, relative to the scene file; a file that
// cannot be read fails at the field, and nothing of it is kept.
std::shared_ptr<const Picture> read_picture_field(
    const TomlReader& fields, const char* field, const std::string& written,
    const std::string& scene_path,
    control::Result<std::shared_ptr<const Picture>, std::string> (*read)(const std::string&)) {
  std::filesystem::path path(written);
  if (path.is_relative()) path = std::filesystem::path(scene_path).parent_path() / path;
  auto picture = read(path.string());
  if (!picture) fields.fail(fields.node(field), field, written + ": " + picture.error());
  return std::move(picture).value();
}

Projector read_projector(const TomlReader& fields, const std::string& scene_path) {
  Projector projector;
  fields.vec3("position_m", kCoordinateLimitM, projector.position_m);
  fields.vec3("target_m", kCoordinateLimitM, projector.target_m);
  fields.vec3("up", kCoordinateLimitM, projector.up);
  fields.number("fov_y_deg", Range<float>{1.0f, 120.0f}, projector.fov_y_deg);
  fields.number("aspect", kAspect, projector.aspect);
  fields.text("gobo", projector.gobo);
  fields.number("intensity", Range<float>{0.0f, 1.0f}, projector.intensity);
  fields.reject_unknown();
  if (names_picture_file(projector.gobo)) {
    projector.gobo_picture =
        read_picture_field(fields, "gobo", projector.gobo, scene_path, read_gobo_luminance);
  } else if (!is_gobo_name(projector.gobo)) {
    fields.fail(fields.node("gobo"), "gobo", "expected \"window\", \"stripes\" or \"PATH.png\"");
  }
  const glm::vec3 aim = projector.target_m - projector.position_m;
  if (glm::length(aim) <= 0.0f)
    fields.fail(fields.node("target_m"), "target_m", "must differ from position_m");
  require_up_off_aim(fields, aim, projector.up, "the projector's aim");
  return projector;
}

control::Update read_controls(const TomlReader& fields) {
  control::Update update;
  for (const auto& [key, node] : fields.table()) {
    std::string name(key.str());
    const control::KeySpec* spec = control::find_key(name);
    if (spec == nullptr) fields.fail(&node, name, "unknown control key");
    std::string text;
    if (auto number = node.value<double>()) {
      std::ostringstream out;
      out.precision(17);
      out << *number;
      text = out.str();
    } else if (auto flag = node.value<bool>()) {
      text = *flag ? "true" : "false";
    } else if (auto word = node.value<std::string>()) {
      text = *word;
    } else {
      fields.fail(&node, name, "expected a number, boolean or string");
    }
    control::Result<control::Value> value = control::parse_value(*spec, text);
    if (!value) fields.fail(&node, name, value.error().message);
    update.push_back({name, value.value()});
  }
  return update;
}

// The array `field`, 1 to max_count items long; `items` names them for the error.
const toml::array& bounded_array(const TomlReader& fields, std::string_view field, size_t max_count,
                                 const std::string& items) {
  const toml::node* node = fields.node(field);
  const toml::array* array = node ? node->as_array() : nullptr;
  if (array == nullptr || array->empty() || array->size() > max_count) {
    fields.fail(node, field, "expected 1 to " + std::to_string(max_count) + " " + items);
  }
  return *array;
}

// [[x, y, z], ...]: at least one, at most max_count points.
std::vector<glm::vec3> read_points(const TomlReader& fields, std::string_view field,
                                   size_t max_count) {
  std::vector<glm::vec3> points;
  for (const toml::node& item : bounded_array(fields, field, max_count, "points [x, y, z]")) {
    points.push_back(fields.vec3_at(item, field, kCoordinateLimitM));
  }
  return points;
}

// [[i, j, k], ...]: at least one triangle, at most max_count, every index < vertex_count.
std::vector<std::array<uint32_t, 3>> read_triangles(const TomlReader& fields,
                                                    std::string_view field, size_t max_count,
                                                    size_t vertex_count) {
  std::vector<std::array<uint32_t, 3>> triangles;
  for (const toml::node& item : bounded_array(fields, field, max_count, "triangles [i, j, k]")) {
    const toml::array* ijk = item.as_array();
    if (ijk == nullptr || ijk->size() != 3) fields.fail(&item, field, "expected [i, j, k]");
    std::array<uint32_t, 3> triangle{};
    for (size_t i = 0; i < 3; ++i) {
      std::optional<int64_t> index = ijk->get(i)->value_exact<int64_t>();
      if (!index || *index < 0 || size_t(*index) >= vertex_count) {
        fields.fail(&item, field,
                    "indices must be integers in [0, " + std::to_string(vertex_count - 1) + "]");
      }
      triangle[i] = uint32_t(*index);
    }
    triangles.push_back(triangle);
  }
  return triangles;
}

// Counts an object's mesh into the scene's totals before it is made. Past a cap the error is at
// `field`'s line, the parameter that sized the mesh (the table's line where it was left out).
void count_mesh(const TomlReader& fields, SceneTotals& totals, std::string_view field,
                const std::string& object, const MeshSize& size) {
  if (std::optional<std::string> over = totals.add(object, size)) {
    fields.fail(fields.node(field), field, *over);
  }
}

SceneObject read_object(const TomlReader& fields, size_t index, const Camera& camera,
                        SceneTotals& totals, const std::string& path) {
  SceneObject object;
  object.name = "object" + std::to_string(index);
  fields.text("name", object.name);
  std::string mesh;
  fields.text("mesh", mesh);
  glm::vec3 translate(0.0f);
  fields.vec3("translate_m", kCoordinateLimitM, translate);
  float scale = 1.0f;
  fields.number("scale", Range<float>{1e-6f, 1e6f}, scale);
  fields.boolean("casts_shadow", object.casts_shadow);
  fields.boolean("receives_shadow", object.receives_shadow);
  fields.boolean("real", object.real);
  object.material = object.name;
  fields.text("material", object.material);
  fields.boolean("glow", object.glow);
  if (mesh == "plane" || mesh == "disc" || mesh == "box") {
    fields.number("reflect", kReflect, object.reflect);
  } else if (const toml::node* reflect = fields.node("reflect")) {
    fields.fail(reflect, "reflect",
                "only a plane, disc or box can be a mirror (this object is a \"" + mesh + "\")");
  }
  const bool mirror = object.reflect > 0.0f;
  const std::string counted = "object[" + std::to_string(index) + "] " + mesh;
  if (fields.table().contains("model")) {
    if (!mesh.empty()) fields.fail(fields.node("mesh"), "mesh", "an object has a mesh or a model");
    read_model_object(fields, path, counted + "model", translate, scale, totals, object);
    return object;
  } else if (mesh == "trefoil") {
    TrefoilParams params;
    fields.number("tube_radius_m", Range<float>{1e-4f, 1e4f}, params.tube_radius_m);
    fields.integer("segments_along", Range<int>{8, kMaxSegmentsAcross}, params.segments_along);
    fields.integer("segments_around", kSegmentsAround, params.segments_around);
    fields.number("strokes_per_m", kStrokesPerM, params.strokes_per_m);
    count_mesh(fields, totals, "segments_along", counted, mesh_size(params));
    object.mesh = make_trefoil_knot(params);
  } else if (mesh == "disc") {
    DiscParams params;
    fields.number("radius_m", kRadiusM, params.radius_m);
    fields.integer("segments_around", kSegmentsAround, params.segments_around);
    // Concentric: one is a fan.
    fields.integer("rings", Range<int>{1, kMaxSegmentsAcross}, params.rings);
    fields.number("strokes_per_m", kStrokesPerM, params.strokes_per_m);
    count_mesh(fields, totals, "rings", counted, mesh_size(params));
    object.mesh = make_disc(params);
    if (mirror) object.mirror_faces = disc_mirror_faces(params.radius_m);
  } else if (mesh == "sphere") {
    SphereParams params;
    fields.number("radius_m", kRadiusM, params.radius_m);
    fields.integer("segments_around", kSegmentsAround, params.segments_around);
    // Pole to pole: one has no area.
    fields.integer("rings", Range<int>{2, kMaxSegmentsAcross}, params.rings);
    fields.number("strokes_per_m", kStrokesPerM, params.strokes_per_m);
    count_mesh(fields, totals, "rings", counted, mesh_size(params));
    object.mesh = make_sphere(params);
  } else if (mesh == "plane") {
    PlaneParams params;
    fields.number("size_x_m", kPlaneSideM, params.size_x_m);
    fields.number("size_z_m", kPlaneSideM, params.size_z_m);
    fields.integer("divisions", Range<int>{1, kMaxSegmentsAcross}, params.divisions);
    fields.number("strokes_per_m", kStrokesPerM, params.strokes_per_m);
    count_mesh(fields, totals, "divisions", counted, mesh_size(params));
    object.mesh = make_plane(params);
    if (mirror) object.mirror_faces = plane_mirror_faces(params.size_x_m, params.size_z_m);
  } else if (mesh == "box") {
    BoxParams params;
    fields.vec3("size_m", kCoordinateLimitM, params.size_m);
    if (glm::any(glm::lessThanEqual(params.size_m, glm::vec3(0.0f)))) {
      fields.fail(fields.node("size_m"), "size_m", "every edge length must be greater than 0");
    }
    fields.number("strokes_per_m", kStrokesPerM, params.strokes_per_m);
    count_mesh(fields, totals, "mesh", counted, mesh_size(params));
    object.mesh = make_box(params);
    if (mirror) object.mirror_faces = box_mirror_faces(params.size_m);
  } else if (mesh == "triangles") {
    // Written out: for the shapes no procedure makes (open and non-manifold sheets,
    // zero-area and repeated triangles: the hard cases).
    constexpr size_t kMaxInlineVertices = 4096, kMaxInlineTriangles = 4096;
    const std::vector<glm::vec3> vertices = read_points(fields, "vertices_m", kMaxInlineVertices);
    const std::vector<std::array<uint32_t, 3>> triangles =
        read_triangles(fields, "triangles", kMaxInlineTriangles, vertices.size());
    float strokes_per_m = kDefaultStrokesPerM;
    fields.number("strokes_per_m", kStrokesPerM, strokes_per_m);
    count_mesh(fields, totals, "triangles", counted, triangle_mesh_size(triangles.size()));
    object.mesh = make_triangle_mesh(vertices, triangles, strokes_per_m);
  } else if (mesh == "billboard") {
    BillboardParams params;
    std::string facing = "axis";
    fields.text("facing", facing);
    if (facing == "screen") {
      params.facing = BillboardFacing::Screen;
    } else if (facing != "axis") {
      fields.fail(fields.node("facing"), "facing", "expected \"screen\" or \"axis\"");
    }
    fields.vec3("axis", kCoordinateLimitM, params.axis);
    if (glm::length(params.axis) <= 0.0f)
      fields.fail(fields.node("axis"), "axis", "must not be zero");
    fields.number("width_m", kBillboardSideM, params.width_m);
    fields.number("height_m", kBillboardSideM, params.height_m);
    fields.number("strokes_per_m", kStrokesPerM, params.strokes_per_m);
    std::string sprite = "tree";
    fields.text("sprite", sprite);
    if (names_picture_file(sprite)) {
      object.sprite = Sprite::Picture;
      object.sprite_picture = read_picture_field(fields, "sprite", sprite, path, read_sprite_alpha);
    } else if (!parse_sprite(sprite, object.sprite)) {
      fields.fail(fields.node("sprite"), "sprite",
                  "expected \"tree\", \"figure\", \"card\" or \"PATH.png\"");
    }
    object.sprite_hatch_per_uv = sprite_hatch_per_uv(params);
    count_mesh(fields, totals, "mesh", counted, kBillboardMeshSize);
    object.mesh = make_billboard(params, billboard_basis(params, camera, translate));
  } else {
    fields.fail(fields.node("mesh"), "mesh",
                "expected \"trefoil\", \"disc\", \"sphere\", \"plane\", \"box\", \"triangles\" or "
                "\"billboard\" (or model = \"PATH\")");
  }
  fields.reject_unknown();
  object.model = glm::scale(glm::translate(glm::mat4(1.0f), translate), glm::vec3(scale));
  return object;
}

// [mixed]: the camera plate. A relative path is taken from the scene file's folder.
PlateSource read_plate(const TomlReader& fields, const std::string& path) {
  PlateSource plate;
  fields.text("plate", plate.path);
  if (plate.path == "camera") {
    glm::ivec2 size_px(640, 360);
    fields.integer("width_px", kPlateSidePx, size_px.x);
    fields.integer("height_px", kPlateSidePx, size_px.y);
    plate.camera = size_px;
  } else if (plate.path.empty()) {
    fields.fail(fields.node("plate"), "plate",
                "expected \"camera\", a video file or an image sequence");
  } else if (std::filesystem::path(plate.path).is_relative()) {
    plate.path = (std::filesystem::path(path).parent_path() / plate.path).string();
  }
  if (double frames_per_s = 0.0;
      fields.number("frames_per_s", Range<double>{0.1, 1000.0}, frames_per_s)) {
    plate.frames_per_s = frames_per_s;
  }
  fields.boolean("loop", plate.loop);
  fields.reject_unknown();
  return plate;
}

Scene read_scene(const TomlReader& top, const std::string& path) {
  Scene scene;
  scene.source_path = path;
  scene.name = std::filesystem::path(path).stem().string();
  top.text("name", scene.name);
  const std::optional<TomlReader> camera = top.section("camera");
  if (!camera) top.fail(nullptr, "camera", "missing table [camera]");
  scene.camera = read_camera(*camera);
  if (const std::optional<TomlReader> light = top.section("light"))
    scene.light = read_light(*light);
  if (const std::optional<TomlReader> projector = top.section("projector")) {
    scene.projector = read_projector(*projector, path);
  }
  if (const std::optional<TomlReader> controls = top.section("controls")) {
    scene.initial_controls = read_controls(*controls);
  }
  if (const std::optional<TomlReader> mixed = top.section("mixed"))
    scene.plate = read_plate(*mixed, path);
  // Read last (below): the probe, the one costly field, is decoded only for a scene that is
  // otherwise good.
  const std::optional<TomlReader> environment = top.section("environment");
  const toml::node* object_node = top.node("object");
  const toml::array* objects = object_node ? object_node->as_array() : nullptr;
  if (objects == nullptr || objects->empty()) {
    top.fail(nullptr, "object", "a scene needs at least one [[object]]");
  }
  if (objects->size() > kMaxSceneObjects) {
    top.fail(objects->get(kMaxSceneObjects), "object",
             "at most " + std::to_string(kMaxSceneObjects) +
                 " [[object]] tables in a scene (this one has " + std::to_string(objects->size()) +
                 "; the G-buffer's object id is 8 bits)");
  }
  SceneTotals totals;
  size_t mirror_plane_count = 0;
  for (size_t i = 0; i < objects->size(); ++i) {
    const toml::table* table = objects->get(i)->as_table();
    if (table == nullptr) top.fail(objects->get(i), "object", "expected a table");
    const TomlReader fields(path, "object[" + std::to_string(i) + "]", *table, util::kSceneWording);
    scene.objects.push_back(read_object(fields, i, scene.camera, totals, path));
    // The camera is the scene's: the planes it sees the front of are known here.
    mirror_plane_count += object_mirror_planes(scene.objects.back(), i, scene.camera.eye_m).size();
    if (mirror_plane_count > kMaxMirrorPlanes) {
      fields.fail(fields.node("reflect"), "reflect",
                  "at most " + std::to_string(kMaxMirrorPlanes) +
                      " mirror planes facing the camera in a scene (a box shows up to 3; this "
                      "object brings the count to " +
                      std::to_string(mirror_plane_count) + ")");
    }
  }
  top.reject_unknown();
  if (environment) scene.environment = read_environment(*environment, path);
  return scene;
}

}  // namespace

Scene load_scene_file(const std::string& path) {
  // A hand-written scene is a few kilobytes; the largest the readers allow (255 objects, each an
  // inline mesh of 4096 points and triangles) is about 80 MB of text, which nobody writes by
  // hand. 16 MB leaves generated scenes room and refuses a wrong path unread.
  constexpr std::size_t kMaxSceneFileBytes = 16'000'000;
  return util::rethrow_as<SceneError>([&] {
    const toml::table root = util::parse_toml_file(path, kMaxSceneFileBytes, "a scene file");
    return read_scene(TomlReader(path, "", root, util::kSceneWording), path);
  });
}

}  // namespace hatchlight::scene
