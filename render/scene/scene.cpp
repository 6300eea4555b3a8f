#include "scene/scene.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include <glm/gtc/matrix_transform.hpp>

#include "control/scene_reference.h"

namespace hatchlight::scene {

glm::mat4 Camera::view() const { return glm::lookAt(eye_m, target_m, up); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_deg), aspect, near_m, far_m);
}

glm::vec4 homogeneous_position(const LightPose& light) {
  return light.type == LightType::Directional ? glm::vec4(-light.direction, 0.0f)
                                              : glm::vec4(light.position_m, 1.0f);
}

LightPose light_pose(const LightRig& rig, float azimuth_deg, float elevation_deg,
                     float distance_m) {
  float azimuth = glm::radians(azimuth_deg);
  float elevation = glm::radians(elevation_deg);
  glm::vec3 towards_light(std::cos(elevation) * std::sin(azimuth), std::sin(elevation),
                          std::cos(elevation) * std::cos(azimuth));
  LightPose pose;
  pose.type = rig.type;
  pose.position_m = rig.orbit_centre_m + distance_m * towards_light;
  pose.direction = -towards_light;
  if (rig.type == LightType::Spot) pose.spot_half_angle_deg = 0.5f * rig.spot_cone_deg;
  pose.area_shape = rig.area_shape;
  pose.area_aspect = rig.area_aspect;
  return pose;
}

LightPose light_pose(const LightRig& rig, const LightControls& controls) {
  return light_pose(rig, float(controls.azimuth_deg), float(controls.elevation_deg),
                    float(controls.distance_m));
}

Aabb Scene::bounds(bool casters, bool receivers) const {
  Aabb box = Aabb::empty();
  for (const SceneObject& object : objects) {
    if ((casters && object.casts_shadow) || (receivers && object.receives_shadow)) {
      Aabb local{object.mesh.bounds_min(), object.mesh.bounds_max()};
      Aabb world = transform_bounds(local, object.model);
      box.expand(world.min_m);
      box.expand(world.max_m);
    }
  }
  return box;
}

namespace {

// Where configuration is looked for, first match wins.
std::vector<std::filesystem::path> config_roots() {
  std::vector<std::filesystem::path> roots;
  if (const char* dir = std::getenv("HATCHLIGHT_CONFIG_DIR")) roots.emplace_back(dir);
  roots.emplace_back(HATCHLIGHT_SOURCE_CONFIG_DIR);
  roots.emplace_back("/etc/hatchlight");
  roots.emplace_back("/usr/share/hatchlight");
  return roots;
}

}  // namespace

std::optional<std::string> find_config_file(const std::string& relative_path) {
  for (const std::filesystem::path& root : config_roots()) {
    std::filesystem::path candidate = root / relative_path;
    if (std::filesystem::exists(candidate)) return candidate.string();
  }
  return std::nullopt;
}

std::string config_search_text() {
  const std::vector<std::filesystem::path> roots = config_roots();
  std::string text;
  for (std::size_t i = 0; i < roots.size(); ++i) {
    text += (i == 0 ? "" : i + 1 == roots.size() ? " or " : ", ") + roots[i].string();
  }
  return text;
}

std::string resolve_scene_path(const std::string& name_or_path) {
  // A name may name a subfolder ("analytic/sphere_over_plane").
  if (control::is_scene_path(name_or_path)) return name_or_path;
  if (std::optional<std::string> found = find_config_file("scenes/" + name_or_path + ".toml")) {
    return *found;
  }
  throw SceneError("scene '" + name_or_path + "': no scenes/" + name_or_path + ".toml in " +
                   config_search_text());
}

}  // namespace hatchlight::scene
