#pragma once
// Exact hard shadows of spheres on flat receivers, per screen pixel, for render tests of
// techniques against analytic cases: which receiver a pixel sees, and whether the segment
// from there to a point light passes through a sphere. Pixels within a margin of a shadow
// edge or a silhouette are left undecided (tessellation and rasterisation blur them).
#include <vector>

#include <glm/glm.hpp>

#include "control/control_state.h"
#include "scene/scene.h"

namespace hatchlight::testing {

struct Sphere {
  glm::vec3 centre_m{0.0f};
  float radius_m = 0.0f;
};

// A flat receiver: y = height_m, within |x|, |z| <= half_size_m (square) or a disc of that
// radius.
struct FlatReceiver {
  float height_m = 0.0f;
  float half_size_m = 0.0f;
  bool disc = false;
};

enum class Predicted : signed char { Undecided = -1, Lit = 0, Shadowed = 1 };

struct PredictedPixel {
  Predicted shadow = Predicted::Undecided;
  int receiver = -1;  // index into the receivers, -1: no receiver seen (decided or not)
  glm::vec3 point_m{0.0f};
};

// A scene of sphere casters over horizontal flat receivers (planes, discs), read back from
// its objects, and its light from the controls (a directional one as a point far away).
struct AnalyticScene {
  std::vector<Sphere> casters;
  std::vector<FlatReceiver> receivers;  // in scene order of the receiving objects
  glm::vec3 light_m{0.0f};
};
AnalyticScene analytic_scene(const scene::Scene& scene, const control::ControlState& controls);

// Rows bottom to top. `margin_fraction`: undecided where the light ray passes within this
// fraction of a sphere's radius of its surface, or a pixel's ray within it of a sphere.
std::vector<PredictedPixel> predict_hard_shadows(const std::vector<Sphere>& casters,
                                                 const std::vector<FlatReceiver>& receivers,
                                                 const glm::vec3& light_m,
                                                 const glm::mat4& view_projection, int width,
                                                 int height, float margin_fraction);

// How a visibility read-back (rows bottom to top, -1 = no surface) matches the prediction
// on decided pixels (of `receiver` only, unless -1).
struct Agreement {
  size_t shadowed = 0, shadowed_dark = 0, lit = 0, lit_bright = 0;
  double shadowed_fraction() const {
    return shadowed ? double(shadowed_dark) / double(shadowed) : 0.0;
  }
  double lit_fraction() const { return lit ? double(lit_bright) / double(lit) : 0.0; }
};
Agreement agreement(const std::vector<PredictedPixel>& predicted,
                    const std::vector<float>& visibility, int receiver = -1);

// The fraction of pixels away from `reference`'s shadow edges (its 7x7 neighbourhood all
// surface and all lit or all shadowed; their number in `compared`) where `tested` is on the
// same side of 0.5.
double agreement_away_from_edges(const std::vector<float>& reference,
                                 const std::vector<float>& tested, int width, int height,
                                 size_t& compared);

// The radius of a point light's shadow of a sphere on a plane straight below both (similar
// triangles on the tangent cone): H r / sqrt((H - h)² - r²), H the light's and h the
// centre's height above the plane.
float umbra_radius_m(const Sphere& sphere, float plane_height_m, const glm::vec3& light_m);

}  // namespace hatchlight::testing
