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
#include "scene/procedural.h"
#include "scene/scene.h"
#include "scene/toml_file.h"

namespace hatchlight::scene {
namespace {

class FieldReader {
 public:
  FieldReader(const std::string& path, const toml::table& table, std::string section)
      : path_(path), table_(table), section_(std::move(section)) {}

  [[noreturn]] void fail(const toml::node* node, const std::string& field,
                         const std::string& message) const {
    const toml::source_region& where = node ? node->source() : table_.source();
    std::ostringstream out;
    out << path_ << ":" << where.begin.line << ": " << qualified(field) << ": " << message;
    throw SceneError(out.str());
  }

  float number(const std::string& field, float fallback, float min, float max) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<double> value = node->value<double>();
    if (!value) fail(node, field, "expected a number");
    if (!std::isfinite(*value) || *value < min || *value > max) {
      fail(node, field, "must be a finite number in [" + trim(min) + ", " + trim(max) + "]");
    }
    return float(*value);
  }

  int integer(const std::string& field, int fallback, int min, int max) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<int64_t> value = node->value<int64_t>();
    if (!value || *value < min || *value > max) {
      fail(node, field, "expected an integer in [" + std::to_string(min) + ", " +
                            std::to_string(max) + "]");
    }
    return int(*value);
  }

  bool boolean(const std::string& field, bool fallback) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<bool> value = node->value<bool>();
    if (!value) fail(node, field, "expected true or false");
    return *value;
  }

  std::string text(const std::string& field, const std::string& fallback) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    std::optional<std::string> value = node->value<std::string>();
    if (!value) fail(node, field, "expected a string");
    return *value;
  }

  glm::vec3 vec3(const std::string& field, glm::vec3 fallback, float limit_m = 1e6f) {
    const toml::node* node = take(field);
    if (node == nullptr) return fallback;
    const toml::array* array = node->as_array();
    if (array == nullptr || array->size() != 3) fail(node, field, "expected [x, y, z]");
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
      std::optional<double> value = array->get(size_t(i))->value<double>();
      if (!value || !std::isfinite(*value) || std::abs(*value) > limit_m) {
        fail(node, field, "components must be finite numbers within ±" + trim(limit_m));
      }
      out[i] = float(*value);
    }
    return out;
  }

  // [[x, y, z], ...]: at least one, at most max_count points.
  std::vector<glm::vec3> vec3_list(const std::string& field, size_t max_count, float limit_m) {
    const toml::node* node = take(field);
    const toml::array* array = node ? node->as_array() : nullptr;
    if (array == nullptr || array->empty() || array->size() > max_count) {
      fail(node, field, "expected 1 to " + std::to_string(max_count) + " points [x, y, z]");
    }
    std::vector<glm::vec3> points;
    for (const toml::node& item : *array) {
      const toml::array* xyz = item.as_array();
      if (xyz == nullptr || xyz->size() != 3) fail(&item, field, "expected [x, y, z]");
      glm::vec3 point;
      for (int i = 0; i < 3; ++i) {
        std::optional<double> value = xyz->get(size_t(i))->value<double>();
        if (!value || !std::isfinite(*value) || std::abs(*value) > limit_m) {
          fail(&item, field, "components must be finite numbers within ±" + trim(limit_m));
        }
        point[i] = float(*value);
      }
      points.push_back(point);
    }
    return points;
  }

  // [[i, j, k], ...]: at least one triangle, at most max_count, every index < vertex_count.
  std::vector<std::array<uint32_t, 3>> index_triples(const std::string& field, size_t max_count,
                                                     size_t vertex_count) {
    const toml::node* node = take(field);
    const toml::array* array = node ? node->as_array() : nullptr;
    if (array == nullptr || array->empty() || array->size() > max_count) {
      fail(node, field, "expected 1 to " + std::to_string(max_count) + " triangles [i, j, k]");
    }
    std::vector<std::array<uint32_t, 3>> triangles;
    for (const toml::node& item : *array) {
      const toml::array* ijk = item.as_array();
      if (ijk == nullptr || ijk->size() != 3) fail(&item, field, "expected [i, j, k]");
      std::array<uint32_t, 3> triangle{};
      for (int i = 0; i < 3; ++i) {
        std::optional<int64_t> index = ijk->get(size_t(i))->value<int64_t>();
        if (!index || *index < 0 || size_t(*index) >= vertex_count) {
          fail(&item, field, "indices must be integers in [0, " + std::to_string(vertex_count - 1) + "]");
        }
        triangle[size_t(i)] = uint32_t(*index);
      }
      triangles.push_back(triangle);
    }
    return triangles;
  }

  // Every field of the table must have been read.
  void reject_unknown() const {
    for (const auto& [key, node] : table_) {
      if (!read_.contains(std::string(key.str()))) {
        fail(&node, std::string(key.str()), "unknown field");
      }
    }
  }

 private:
  const toml::node* take(const std::string& field) {
    read_.insert(field);
    return table_.get(field);
  }
  std::string qualified(const std::string& field) const {
    return section_.empty() ? field : section_ + "." + field;
  }
  static std::string trim(float value) {
    std::ostringstream out;
    out << value;
    return out.str();
  }

  const std::string& path_;
  const toml::table& table_;
  std::string section_;
  std::set<std::string> read_;
};

const toml::table& require_table(const std::string& path, const toml::table& root,
                                 const std::string& name) {
  const toml::table* table = root.get_as<toml::table>(name);
  if (table == nullptr) {
    throw SceneError(path + ":" + std::to_string(root.source().begin.line) + ": " + name +
                     ": missing table [" + name + "]");
  }
  return *table;
}

Camera read_camera(const std::string& path, const toml::table& table) {
  FieldReader fields(path, table, "camera");
  Camera camera;
  camera.eye_m = fields.vec3("eye_m", camera.eye_m);
  camera.target_m = fields.vec3("target_m", camera.target_m);
  camera.fov_y_deg = fields.number("fov_y_deg", camera.fov_y_deg, 1.0f, 170.0f);
  camera.near_m = fields.number("near_m", camera.near_m, 1e-5f, 1e5f);
  camera.far_m = fields.number("far_m", camera.far_m, 1e-4f, 1e7f);
  fields.reject_unknown();
  if (camera.far_m <= camera.near_m) fields.fail(nullptr, "far_m", "must be greater than near_m");
  if (glm::length(camera.eye_m - camera.target_m) <= 0.0f) {
    fields.fail(nullptr, "target_m", "must differ from eye_m");
  }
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

SceneObject read_object(const std::string& path, const toml::table& table, size_t index) {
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
    const float strokes_per_m = fields.number("strokes_per_m", 2.2f, 1e-6f, 1e4f);
    object.mesh = make_triangle_mesh(vertices, triangles, strokes_per_m);
  } else {
    fields.fail(table.get("mesh"), "mesh",
                "expected \"trefoil\", \"disc\", \"sphere\", \"plane\", \"box\" or \"triangles\"");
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
  const toml::table* controls = root.get_as<toml::table>("controls");
  if (controls != nullptr) scene.initial_controls = read_controls(path, *controls);
  const toml::table* mixed = root.get_as<toml::table>("mixed");
  if (mixed != nullptr) scene.plate = read_plate(path, *mixed);
  const toml::array* objects = root.get_as<toml::array>("object");
  if (objects == nullptr || objects->empty()) {
    top.fail(nullptr, "object", "a scene needs at least one [[object]]");
  }
  for (size_t i = 0; i < objects->size(); ++i) {
    const toml::table* table = objects->get(i)->as_table();
    if (table == nullptr) top.fail(objects->get(i), "object", "expected a table");
    scene.objects.push_back(read_object(path, *table, i));
  }
  for (const auto& [key, node] : root) {
    std::string name(key.str());
    if (name != "name" && name != "camera" && name != "light" && name != "controls" &&
        name != "object" && name != "mixed") {
      top.fail(&node, name, "unknown field");
    }
  }
  return scene;
}

}  // namespace hatchlight::scene
