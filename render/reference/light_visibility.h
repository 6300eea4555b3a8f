#pragma once
// How much of the light a surface point sees: shadow rays against the casters' BVH. Hard
// lights (point, directional) take one ray; an area light is a disc sampled by stratified
// Monte Carlo.
#include <cstdint>
#include <span>

#include "reference/bvh.h"
#include "reference/sprite_cutouts.h"
#include "scene/scene.h"

namespace hatchlight::reference {

enum class LightMode { Hard, Area };

struct ReferenceLight {
  scene::LightPose pose;
  // Area mode: the disc's radius. A point light's disc is centred on the light and faces the
  // scene centre (pose.direction); a directional light's disc faces along pose.direction at
  // distance_m from the surface point, so its angular radius is atan(radius_m / distance_m).
  float radius_m = 0.0f;
  float distance_m = 1.0f;
};

struct LightSampling {
  LightMode mode = LightMode::Hard;
  int strata_per_axis = 32;  // area mode: strata_per_axis² shadow rays per point
};

class LightVisibility {
 public:
  // `ray_offset_m`: how far shadow rays start off the surface, along its geometric normal
  // towards the light, so a surface does not shadow itself through rounding.
  // `cut_outs`: the casters' picture sprites, passed through where transparent.
  LightVisibility(std::span<const Triangle> casters, float ray_offset_m,
                  SpriteCutOuts cut_outs = {});

  // 1 lit … 0 shadowed. `seed` fixes the area samples' jitter (one seed per pixel).
  float visibility(const glm::vec3& point_m, const glm::vec3& geometric_normal,
                   const ReferenceLight& light, const LightSampling& sampling, uint64_t seed) const;

 private:
  bool blocked(const glm::vec3& origin_m, const glm::vec3& sample_offset_m,
               const ReferenceLight& light) const;

  Bvh casters_;
  float ray_offset_m_;
  SpriteCutOuts cut_outs_;
};

}  // namespace hatchlight::reference
