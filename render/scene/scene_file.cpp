// Scene files (config/scenes/*.toml). Every value is checked; an error names the file,
// the line and the field, and unknown fields are errors too (a typo must not pass silently).
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <toml++/toml.h>

#include "control/vocabulary.h"
#include "scene/gobo.h"
#include "scene/procedural.h"
#include "scene/scene.h"
#include "scene/toml_field_reader.h"
#include "scene/toml_file.h"

namespace hatchlight::scene {
namespace {

using FieldReader = TomlFieldReader<SceneError>;

const toml::table& require_table(const std::string& path, const toml::table& root,
                                 const std::string& name) {
  const toml::table* table = root.get_as<toml::table>(name);
  if (table == nullptr) {
    throw SceneError(path + ":" + std::to_string(root.source().begin.line) + ": " + name +
                     ": missing table [" + name + "]");
  }
  return *table;
}

// A look-at frame (camera, projector) needs an up that is not along its aim.
void require_up_off_aim(FieldReader& fields, const toml::table& table, const glm::vec3& aim,
                        const glm::vec3& up, const std::string& aim_name) {
  if (glm::length(glm::cross(aim, up)) <= 1e-6f * glm::length(aim) * glm::length(up)) {
    fields.fail(table.get("up"), "up", "must not be parallel to " + aim_name);
  }
}

Camera read_camera(const std::string& path, const toml::table& table) {
  FieldReader fields(path, table, "camera");
  Camera camera;
  camera.eye_m = fields.vec3("eye_m", camera.eye_m);
  camera.target_m = fields.vec3("target_m", camera.target_m);
  camera.up = fields.vec3("up", camera.up);
  camera.fov_y_deg = fields.number("fov_y_deg", camera.fov_y_deg, 1.0f, 170.0f);
  camera.near_m = fields.number("near_m", camera.near_m, 1e-5f, 1e5f);
  camera.far_m = fields.number("far_m", camera.far_m, 1e-4f, 1e7f);
  fields.reject_unknown();
  if (camera.far_m <= camera.near_m) fields.fail(nullptr, "far_m", "must be greater than near_m");
  if (glm::length(camera.eye_m - camera.target_m) <= 0.0f) {
    fields.fail(nullptr, "target_m", "must differ from eye_m");
  }
  require_up_off_aim(fields, table, camera.target_m - camera.eye_m, camera.up,
                     "the view direction (eye_m to target_m)");
  return camera;
}

LightRig read_light(const std::string& path, const toml::table& table) {
  FieldReader fields(path, table, "light");
  LightRig rig;
  std::string type = fields.text("type", "point");
  if (type == "point") {
    rig.type = LightType::Point;
  } else if (type == "spot") {
    rig.type = LightType::Spot;
  } else if (type == "directional") {
    rig.type = LightType::Directional;
  } else {
    fields.fail(table.get("type"), "type", "expected \"point\", \"spot\" or \"directional\"");
  }
  rig.orbit_centre_m = fields.vec3("orbit_centre_m", rig.orbit_centre_m);
  if (rig.type == LightType::Spot) {
    rig.spot_cone_deg = fields.number("cone_deg", rig.spot_cone_deg, 1.0f, 120.0f);
  }
  const std::string shape = fields.text("area_shape", "disc");
  if (shape == "rectangle") {
    rig.area_shape = AreaShape::Rectangle;
    rig.area_aspect = fields.number("area_aspect", rig.area_aspect, 0.1f, 10.0f);
  } else if (shape != "disc") {
    fields.fail(table.get("area_shape"), "area_shape", "expected \"disc\" or \"rectangle\"");
  }
  fields.reject_unknown();
  return rig;
}

Projector read_projector(const std::string& path, const toml::table& table) {
  FieldReader fields(path, table, "projector");
  Projector projector;
  projector.position_m = fields.vec3("position_m", projector.position_m);
  projector.target_m = fields.vec3("target_m", projector.target_m);
  projector.up = fields.vec3("up", projector.up);
  projector.fov_y_deg = fields.number("fov_y_deg", projector.fov_y_deg, 1.0f, 120.0f);
  projector.aspect = fields.number("aspect", projector.aspect, 0.1f, 10.0f);
  projector.gobo = fields.text("gobo", projector.gobo);
  projector.intensity = fields.number("intensity", projector.intensity, 0.0f, 1.0f);
  fields.reject_unknown();
  if (!is_gobo_name(projector.gobo)) {
    fields.fail(table.get("gobo"), "gobo", "expected \"window\" or \"stripes\"");
  }
  const glm::vec3 aim = projector.target_m - projector.position_m;
  if (glm::length(aim) <= 0.0f) fields.fail(table.get("target_m"), "target_m", "must differ from position_m");
  require_up_off_aim(fields, table, aim, projector.up, "the projector's aim");
  return projector;
}

control::Update read_controls(const std::string& path, const toml::table& table) {
  control::Update update;
  for (const auto& [key, node] : table) {
    std::string name(key.str());
    std::string line = path + ":" + std::to_string(node.source().begin.line) + ": controls." + name;
    const control::KeySpec* spec = control::find_key(name);
    if (spec == nullptr) throw SceneError(line + ": unknown control key");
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
      throw SceneError(line + ": expected a number, boolean or string");
    }
    control::Result<control::Value> value = control::parse_value(*spec, text);
    if (!value) throw SceneError(line + ": " + value.error().message);
    update.push_back({name, value.value()});
  }
  return update;
}

SceneObject read_object(const std::string& path, const toml::table& table, size_t index,
                        const Camera& camera) {
  FieldReader fields(path, table, "object[" + std::to_string(index) + "]");
  SceneObject object;
  object.name = fields.text("name", "object" + std::to_string(index));
  std::string mesh = fields.text("mesh", "");
  glm::vec3 translate = fields.vec3("translate_m", glm::vec3(0.0f));
  float scale = fields.number("scale", 1.0f, 1e-6f, 1e6f);
  object.casts_shadow = fields.boolean("casts_shadow", true);
  object.receives_shadow = fields.boolean("receives_shadow", true);
  object.real = fields.boolean("real", false);
  object.material = fields.text("material", object.name);
  object.glow = fields.boolean("glow", false);
  if (mesh == "trefoil") {
    TrefoilParams params;
    params.tube_radius_m = fields.number("tube_radius_m", params.tube_radius_m, 1e-4f, 1e4f);
    params.segments_along = fields.integer("segments_along", params.segments_along, 8, 4096);
    params.segments_around = fields.integer("segments_around", params.segments_around, 3, 256);
    params.strokes_per_m = fields.number("strokes_per_m", params.strokes_per_m, 1e-4f, 1e4f);
    object.mesh = make_trefoil_knot(params);
  } else if (mesh == "disc") {
    DiscParams params;
    params.radius_m = fields.number("radius_m", params.radius_m, 1e-4f, 1e6f);
    params.segments_around = fields.integer("segments_around", params.segments_around, 3, 4096);
    params.rings = fields.integer("rings", params.rings, 1, 1024);
    params.strokes_per_m = fields.number("strokes_per_m", params.strokes_per_m, 1e-6f, 1e4f);
    object.mesh = make_disc(params);
  } else if (mesh == "sphere") {
    SphereParams params;
    params.radius_m = fields.number("radius_m", params.radius_m, 1e-6f, 1e6f);
    params.segments_around = fields.integer("segments_around", params.segments_around, 3, 4096);
    params.rings = fields.integer("rings", params.rings, 2, 4096);
    params.strokes_per_m = fields.number("strokes_per_m", params.strokes_per_m, 1e-6f, 1e4f);
    object.mesh = make_sphere(params);
  } else if (mesh == "plane") {
    PlaneParams params;
    params.size_x_m = fields.number("size_x_m", params.size_x_m, 1e-6f, 1e7f);
    params.size_z_m = fields.number("size_z_m", params.size_z_m, 1e-6f, 1e7f);
    params.divisions = fields.integer("divisions", params.divisions, 1, 1024);
    params.strokes_per_m = fields.number("strokes_per_m", params.strokes_per_m, 1e-6f, 1e4f);
    object.mesh = make_plane(params);
  } else if (mesh == "box") {
    BoxParams params;
    params.size_m = fields.vec3("size_m", params.size_m, 1e6f);
    if (glm::any(glm::lessThanEqual(params.size_m, glm::vec3(0.0f)))) {
      fields.fail(table.get("size_m"), "size_m", "every edge length must be greater than 0");
    }
    params.strokes_per_m = fields.number("strokes_per_m", params.strokes_per_m, 1e-6f, 1e4f);
    object.mesh = make_box(params);
  } else if (mesh == "triangles") {
    // Written out: for the shapes no procedure makes (open and non-manifold sheets,
    // zero-area and repeated triangles: the hard cases).
    constexpr size_t kMaxInlineVertices = 4096, kMaxInlineTriangles = 4096;
    const std::vector<glm::vec3> vertices = fields.vec3_list("vertices_m", kMaxInlineVertices, 1e6f);
    const std::vector<std::array<uint32_t, 3>> triangles =
        fields.index_triples("triangles", kMaxInlineTriangles, vertices.size());
    const float strokes_per_m = fields.number("strokes_per_m", kDefaultStrokesPerM, 1e-6f, 1e4f);
    object.mesh = make_triangle_mesh(vertices, triangles, strokes_per_m);
  } else if (mesh == "billboard") {
    BillboardParams params;
    const std::string facing = fields.text("facing", "axis");
    if (facing == "screen") {
      params.facing = BillboardFacing::Screen;
    } else if (facing != "axis") {
      fields.fail(table.get("facing"), "facing", "expected \"screen\" or \"axis\"");
    }
    params.axis = fields.vec3("axis", params.axis);
    if (glm::length(params.axis) <= 0.0f) fields.fail(table.get("axis"), "axis", "must not be zero");
    params.width_m = fields.number("width_m", params.width_m, 1e-4f, 1e4f);
    params.height_m = fields.number("height_m", params.height_m, 1e-4f, 1e4f);
    params.strokes_per_m = fields.number("strokes_per_m", params.strokes_per_m, 1e-4f, 1e4f);
    if (!parse_sprite(fields.text("sprite", "tree"), object.sprite)) {
      fields.fail(table.get("sprite"), "sprite", "expected \"tree\", \"figure\" or \"card\"");
    }
    object.sprite_hatch_per_uv = sprite_hatch_per_uv(params);
    object.mesh = make_billboard(params, billboard_basis(params, camera, translate));
  } else {
    fields.fail(table.get("mesh"), "mesh",
                "expected \"trefoil\", \"disc\", \"sphere\", \"plane\", \"box\", \"triangles\" or \"billboard\"");
  }
  fields.reject_unknown();
  object.model = glm::scale(glm::translate(glm::mat4(1.0f), translate), glm::vec3(scale));
  return object;
}

// [mixed]: the camera plate. A relative path is taken from the scene file's folder.
PlateSource read_plate(const std::string& path, const toml::table& table) {
  FieldReader fields(path, table, "mixed");
  PlateSource plate;
  plate.path = fields.text("plate", "");
  if (plate.path == "camera") {
    plate.camera = glm::ivec2(fields.integer("width_px", 640, 16, 4096), fields.integer("height_px", 360, 16, 4096));
  } else if (plate.path.empty()) {
    fields.fail(table.get("plate"), "plate", "expected \"camera\", a video file or an image sequence");
  } else if (std::filesystem::path(plate.path).is_relative()) {
    plate.path = (std::filesystem::path(path).parent_path() / plate.path).string();
  }
  if (table.get("frames_per_s") != nullptr) plate.frames_per_s = fields.number("frames_per_s", 30.0f, 0.1f, 1000.0f);
  plate.loop = fields.boolean("loop", plate.loop);
  fields.reject_unknown();
  return plate;
}

}  // namespace

Scene load_scene_file(const std::string& path) {
  const toml::table root = parse_toml_file<SceneError>(path);
  Scene scene;
  scene.source_path = path;
  FieldReader top(path, root, "");
  scene.name = top.text("name", std::filesystem::path(path).stem().string());
  scene.camera = read_camera(path, require_table(path, root, "camera"));
  const toml::table* light = root.get_as<toml::table>("light");
  if (light != nullptr) scene.light = read_light(path, *light);
  if (const toml::table* projector = root.get_as<toml::table>("projector")) {
    scene.projector = read_projector(path, *projector);
  }
  const toml::table* controls = root.get_as<toml::table>("controls");
  if (controls != nullptr) scene.initial_controls = read_controls(path, *controls);
  const toml::table* mixed = root.get_as<toml::table>("mixed");
  if (mixed != nullptr) scene.plate = read_plate(path, *mixed);
  const toml::array* objects = root.get_as<toml::array>("object");
  if (objects == nullptr || objects->empty()) {
    top.fail(nullptr, "object", "a scene needs at least one [[object]]");
  }
  if (objects->size() > kMaxSceneObjects) {
    top.fail(objects->get(kMaxSceneObjects), "object",
             "at most " + std::to_string(kMaxSceneObjects) + " [[object]] tables in a scene (this one has " +
                 std::to_string(objects->size()) + "; the G-buffer's object id is 8 bits)");
  }
  for (size_t i = 0; i < objects->size(); ++i) {
    const toml::table* table = objects->get(i)->as_table();
    if (table == nullptr) top.fail(objects->get(i), "object", "expected a table");
    scene.objects.push_back(read_object(path, *table, i, scene.camera));
  }
  for (const auto& [key, node] : root) {
    std::string name(key.str());
    if (name != "name" && name != "camera" && name != "light" && name != "controls" &&
        name != "object" && name != "mixed" && name != "projector") {
      top.fail(&node, name, "unknown field");
    }
  }
  return scene;
}

}  // namespace hatchlight::scene
