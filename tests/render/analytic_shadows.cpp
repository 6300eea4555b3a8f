#include "analytic_shadows.h"

#include <cmath>

namespace hatchlight::testing {
namespace {

// Distance from `centre` to the segment a-b.
float distance_to_segment(const glm::vec3& centre, const glm::vec3& a, const glm::vec3& b) {
  const glm::vec3 ab = b - a;
  const float t = glm::clamp(glm::dot(centre - a, ab) / glm::dot(ab, ab), 0.0f, 1.0f);
  return glm::distance(centre, a + t * ab);
}

}  // namespace

AnalyticScene analytic_scene(const scene::Scene& scene, const control::ControlState& controls) {
  AnalyticScene out;
  for (const scene::SceneObject& object : scene.objects) {
    const scene::Aabb box =
        scene::transform_bounds({object.mesh.bounds_min(), object.mesh.bounds_max()}, object.model);
    const glm::vec3 size = box.max_m - box.min_m;
    if (size.y < 1e-6f) {
      // A square has a vertex at its corner; a disc does not.
      bool corner = false;
      for (const scene::Vertex& v : object.mesh.vertices) {
        corner = corner || glm::distance(glm::vec3(object.model * glm::vec4(v.position_m, 1.0f)),
                                         box.max_m) < 1e-4f;
      }
      out.receivers.push_back({box.min_m.y, 0.5f * size.x, !corner});
    } else if (object.casts_shadow) {
      out.casters.push_back({box.centre(), 0.5f * size.x});
    }
  }
  const scene::LightPose light = scene::light_pose(
      scene.light, float(controls.number("light.azimuth")),
      float(controls.number("light.elevation")), float(controls.number("light.distance")));
  // A directional light as a point so far away that its rays are parallel to a float's
  // precision over the scene.
  constexpr float kSunDistanceM = 1e5f;
  out.light_m = light.type == scene::LightType::Directional
                    ? scene.light.orbit_centre_m - kSunDistanceM * light.direction
                    : light.position_m;
  return out;
}

std::vector<PredictedPixel> predict_hard_shadows(const std::vector<Sphere>& casters,
                                                 const std::vector<FlatReceiver>& receivers,
                                                 const glm::vec3& light_m,
                                                 const glm::mat4& view_projection, int width,
                                                 int height, float margin_fraction) {
  const glm::mat4 inverse = glm::inverse(view_projection);
  std::vector<PredictedPixel> pixels(size_t(width) * size_t(height));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::vec2 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                          (float(y) + 0.5f) / float(height) * 2.0f - 1.0f);
      glm::vec4 near = inverse * glm::vec4(ndc, -1.0f, 1.0f),
                far = inverse * glm::vec4(ndc, 1.0f, 1.0f);
      const glm::vec3 origin = glm::vec3(near) / near.w;
      const glm::vec3 direction = glm::normalize(glm::vec3(far) / far.w - origin);
      PredictedPixel& pixel = pixels[size_t(y) * size_t(width) + size_t(x)];
      // The nearest receiver along the ray.
      float nearest_t = 1e30f;
      for (size_t r = 0; r < receivers.size(); ++r) {
        if (std::abs(direction.y) < 1e-6f) continue;
        const float t = (receivers[r].height_m - origin.y) / direction.y;
        if (t <= 0.0f || t >= nearest_t) continue;
        const glm::vec3 p = origin + t * direction;
        const float half = receivers[r].half_size_m;
        const bool inside = receivers[r].disc ? std::hypot(p.x, p.z) <= half
                                              : std::abs(p.x) <= half && std::abs(p.z) <= half;
        if (!inside) continue;
        nearest_t = t;
        pixel.receiver = int(r);
        pixel.point_m = p;
      }
      // A sphere in front of it (or near its silhouette) hides the decision.
      bool hidden = false;
      for (const Sphere& s : casters) {
        const float along = glm::dot(s.centre_m - origin, direction);
        const float miss = glm::distance(s.centre_m, origin + along * direction);
        hidden = hidden || (along > 0.0f && along < nearest_t &&
                            miss < s.radius_m * (1.0f + margin_fraction));
      }
      if (pixel.receiver < 0 || hidden) {
        pixel.receiver = hidden ? -1 : pixel.receiver;
        continue;
      }
      // Near a receiver's rim the pixel may see either side of it.
      const FlatReceiver& seen = receivers[size_t(pixel.receiver)];
      const float rim_m =
          seen.disc
              ? seen.half_size_m - std::hypot(pixel.point_m.x, pixel.point_m.z)
              : seen.half_size_m - std::max(std::abs(pixel.point_m.x), std::abs(pixel.point_m.z));
      if (rim_m < 0.02f * seen.half_size_m) continue;
      bool shadowed = false, near_edge = false;
      for (const Sphere& s : casters) {
        const float d = distance_to_segment(s.centre_m, pixel.point_m, light_m);
        shadowed = shadowed || d < s.radius_m * (1.0f - margin_fraction);
        near_edge = near_edge || std::abs(d - s.radius_m) <= s.radius_m * margin_fraction;
      }
      pixel.shadow = shadowed    ? Predicted::Shadowed
                     : near_edge ? Predicted::Undecided
                                 : Predicted::Lit;
    }
  }
  return pixels;
}

Agreement agreement(const std::vector<PredictedPixel>& predicted,
                    const std::vector<float>& visibility, int receiver) {
  Agreement a;
  for (size_t i = 0; i < predicted.size(); ++i) {
    const PredictedPixel& p = predicted[i];
    if (p.shadow == Predicted::Undecided || visibility[i] < 0.0f) continue;
    if (receiver >= 0 && p.receiver != receiver) continue;
    if (p.shadow == Predicted::Shadowed) {
      ++a.shadowed;
      a.shadowed_dark += visibility[i] < 0.5f;
    } else {
      ++a.lit;
      a.lit_bright += visibility[i] >= 0.5f;
    }
  }
  return a;
}

double agreement_away_from_edges(const std::vector<float>& reference,
                                 const std::vector<float>& tested, int width, int height,
                                 size_t& compared) {
  constexpr int kEdgeRadiusPx = 3;
  size_t agree = 0;
  compared = 0;
  auto at = [width](const std::vector<float>& v, int x, int y) {
    return v[size_t(y) * size_t(width) + size_t(x)];
  };
  for (int y = kEdgeRadiusPx; y < height - kEdgeRadiusPx; ++y) {
    for (int x = kEdgeRadiusPx; x < width - kEdgeRadiusPx; ++x) {
      const bool dark = at(reference, x, y) < 0.5f;
      bool uniform = true;
      for (int dy = -kEdgeRadiusPx; dy <= kEdgeRadiusPx && uniform; ++dy) {
        for (int dx = -kEdgeRadiusPx; dx <= kEdgeRadiusPx && uniform; ++dx) {
          const float v = at(reference, x + dx, y + dy);
          uniform = v >= 0.0f && (v < 0.5f) == dark;
        }
      }
      if (!uniform) continue;
      ++compared;
      agree += (at(tested, x, y) < 0.5f) == dark;
    }
  }
  return compared ? double(agree) / double(compared) : 0.0;
}

float umbra_radius_m(const Sphere& sphere, float plane_height_m, const glm::vec3& light_m) {
  const float light_height = light_m.y - plane_height_m;
  const float centre_below_light = light_m.y - sphere.centre_m.y;
  const float r = sphere.radius_m;
  return light_height * r / std::sqrt(centre_below_light * centre_below_light - r * r);
}

}  // namespace hatchlight::testing
