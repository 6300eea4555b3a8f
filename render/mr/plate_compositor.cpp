#include "mr/plate_compositor.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "reference/scene_view.h"
#include "reference/visibility_image.h"

namespace hatchlight::mr {
namespace {

// The real-shadow estimate is cast at 1/4 of the frame's resolution in each direction (1/16 of
// the rays: ~4 ms instead of ~70 ms at 640×480 on one core, so a moving light keeps up with the
// camera); its 4-pixel steps lie well inside the detector's search band (12 px), which puts
// the border on the photo's own edge.
constexpr int kEstimateDownscale = 4;
// A frame may be this much wider or narrower than the view (rounding of odd sensor sizes).
constexpr float kAspectTolerance = 0.01f;
// ρ where the frame shows no real shadow to measure it on: a shadow on matte paper under one
// lamp and room light, about what the shared photos' shadows measure.
constexpr double kUnmeasuredRho = 0.55;

bool same_light(const scene::LightPose& a, const scene::LightPose& b) {
  return a.type == b.type && a.position_m == b.position_m && a.direction == b.direction &&
         a.spot_half_angle_deg == b.spot_half_angle_deg;
}

// The reference's images run bottom to top; OpenCV's and the plate's top to bottom.
template <typename T>
cv::Mat top_down(const std::vector<T>& bottom_up, int width_px, int height_px, int type) {
  cv::Mat image(height_px, width_px, type);
  for (int row = 0; row < height_px; ++row) {
    const T* source = bottom_up.data() + size_t(height_px - 1 - row) * size_t(width_px);
    std::copy(source, source + width_px, image.ptr<T>(row));
  }
  return image;
}

}  // namespace

PlateCompositor::PlateCompositor(const scene::Scene& scene, float view_aspect,
                                 DetectionParams params)
    : view_aspect_(view_aspect), params_(params) {
  real_scene_.camera = scene.camera;
  real_scene_.light = scene.light;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (!scene.objects[i].real) continue;
    real_scene_.objects.push_back(scene.objects[i]);
    scene_index_.push_back(int(i));
  }
  real_casters_.emplace(reference::scene_casters(real_scene_));
}

void PlateCompositor::locate_real_surfaces(int width_px, int height_px) {
  std::vector<int32_t> objects;
  for (const reference::SurfaceHit& hit : reference::visible_surfaces(
           real_scene_, reference::camera_view(real_scene_, width_px, height_px))) {
    objects.push_back(hit.object);
  }
  real_object_ = top_down(objects, width_px, height_px, CV_32SC1);
  estimate_size_ = {std::max(1, width_px / kEstimateDownscale),
                    std::max(1, height_px / kEstimateDownscale)};
  estimate_hits_ = reference::visible_surfaces(
      real_scene_,
      reference::camera_view(real_scene_, estimate_size_.width, estimate_size_.height));
  material_regions_.clear();
  for (size_t i = 0; i < real_scene_.objects.size(); ++i) {
    cv::Mat& region = material_regions_[real_scene_.objects[i].material];
    if (region.empty()) region = cv::Mat::zeros(height_px, width_px, CV_8UC1);
    region.setTo(255, real_object_ == int(i));
  }
  estimated_for_.reset();
}

void PlateCompositor::estimate_real_shadows(const reference::ReferenceLight& light) {
  if (estimated_for_ && same_light(*estimated_for_, light.pose)) return;
  const cv::Mat visibility = top_down(
      reference::surface_visibility(real_scene_, *real_casters_, estimate_hits_,
                                    estimate_size_.width, light, {reference::LightMode::Hard, 1}),
      estimate_size_.width, estimate_size_.height, CV_32FC1);
  // Shadowed: a real surface (≥ 0) that sees less than half the light.
  const cv::Mat coarse = (visibility >= 0.0f) & (visibility < 0.5f);
  cv::resize(coarse, estimate_, real_object_.size(), 0.0, 0.0, cv::INTER_NEAREST);
  estimated_for_ = light.pose;
}

scene::Plate PlateCompositor::composite(const cv::Mat& bgr,
                                        const reference::ReferenceLight& light) {
  if (bgr.empty() || bgr.type() != CV_8UC3)
    throw std::invalid_argument("camera frame: expected 8-bit BGR pixels");
  const float aspect = float(bgr.cols) / float(bgr.rows);
  if (std::abs(aspect / view_aspect_ - 1.0f) > kAspectTolerance) {
    throw std::invalid_argument("camera frame: " + std::to_string(bgr.cols) + "×" +
                                std::to_string(bgr.rows) + " does not have the view's aspect " +
                                std::to_string(view_aspect_));
  }
  if (real_object_.cols != bgr.cols || real_object_.rows != bgr.rows)
    locate_real_surfaces(bgr.cols, bgr.rows);
  estimate_real_shadows(light);
  detection_ = detect_shadow(bgr, estimate_, params_);

  scene::Plate plate;
  plate.width_px = bgr.cols;
  plate.height_px = bgr.rows;
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  plate.rgb.assign(rgb.datastart, rgb.dataend);
  // Protected where the photo shows a real shadow, and where the geometry says real casters
  // shadow it: the renderer's visibility counts real casters too, and their shadow is the
  // photo's to show (darkening there again would double it, or invent one the photo lacks).
  cv::Mat protection = cv::max(detection_.mask, estimate_);
  plate.real_shadow.assign(protection.datastart, protection.dataend);
  // ρ once per material: its own where it shows a real shadow; else the frame's; else a
  // typical one.
  const cv::Mat hard_shadow = detection_.hard_mask >= 128;
  std::map<std::string, glm::vec3> material_rho_rgb;
  for (const auto& [material, region] : material_regions_) {
    std::array<double, 3> rho_bgr = {kUnmeasuredRho, kUnmeasuredRho, kUnmeasuredRho};
    if (cv::countNonZero(region & hard_shadow) > 0) {
      rho_bgr = shadow_scale(bgr, detection_.hard_mask, region);
    } else if (detection_.shadow_px > 0) {
      rho_bgr = detection_.rho_bgr;
    }
    material_rho_rgb[material] = glm::vec3(float(rho_bgr[2]), float(rho_bgr[1]), float(rho_bgr[0]));
  }
  for (size_t i = 0; i < real_scene_.objects.size(); ++i) {
    const size_t id = size_t(scene_index_[i]) + 1;  // scenes hold at most kMaxSceneObjects
    plate.rho_rgb[id] = material_rho_rgb.at(real_scene_.objects[i].material);
    plate.real[id] = true;
  }
  return plate;
}

}  // namespace hatchlight::mr
