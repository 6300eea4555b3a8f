#include "reference/scene_export.h"

#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <spdlog/fmt/fmt.h>

#include "reference/world_triangles.h"

namespace hatchlight::reference {
namespace {

nlohmann::json column_major(const glm::mat4& matrix) {
  const float* values = glm::value_ptr(matrix);
  return nlohmann::json(std::vector<float>(values, values + 16));
}

nlohmann::json vector3(const glm::vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }

std::string light_type_name(const ReferenceLight& light) {
  if (light.pose.type == scene::LightType::Directional) return "directional";
  if (light.pose.type == scene::LightType::Spot) return "spot";
  return light.radius_m > 0.0f ? "area" : "point";
}

}  // namespace

std::string encode_scene_obj(const scene::Scene& scene) {
  std::string obj;  // `v` and `f` lines only (the format): no header comment
  size_t first_vertex = 1;
  for (const scene::SceneObject& object : scene.objects) {
    if (!casts_or_receives(object)) continue;
    const std::vector<glm::vec3> positions = world_positions(object);
    for (const glm::vec3& p : positions) obj += fmt::format("v {} {} {}\n", p.x, p.y, p.z);
    const std::vector<uint32_t>& indices = object.mesh.indices;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
      obj += fmt::format("f {} {} {}\n", first_vertex + indices[i], first_vertex + indices[i + 1],
                         first_vertex + indices[i + 2]);
    }
    first_vertex += positions.size();
  }
  return obj;
}

std::string encode_view_json(const SceneView& view) {
  const ReferenceLight& light = view.light;
  nlohmann::json json = {
      {"width", view.camera.width_px},
      {"height", view.camera.height_px},
      {"view", column_major(view.camera.view)},
      {"proj", column_major(view.camera.projection)},
      {"light",
       {{"type", light_type_name(light)},
        {"position", vector3(light.pose.position_m)},
        {"direction", vector3(light.pose.direction)},
        {"radius", light.radius_m}}},
  };
  if (light.radius_m > 0.0f && light.pose.area_shape == scene::AreaShape::Rectangle) {
    // Beyond the fixed fields: a rectangle light, radius m in half-width, radius / aspect in
    // half-height, facing along direction.
    json["light"]["shape"] = "rectangle";
    json["light"]["aspect"] = light.pose.area_aspect;
  }
  return json.dump(2) + "\n";
}

}  // namespace hatchlight::reference
