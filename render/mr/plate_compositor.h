#pragma once
// Mixed reality, per camera frame (after Jacobs et al.): the scene's real objects (planes and
// boxes approximating the table and what stands on it) lit by the scene's light — the
// approximate real light — give a geometric estimate of where real shadows fall; the detector
// refines it against the frame (render/mr/shadow_detection.h); ρ is measured per material.
// The result is what the renderer composites (scene::Plate). Pure CPU: frames in, plates out.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "scene/plate.h"
#include "mr/shadow_detection.h"
#include "reference/light_visibility.h"
#include "reference/visibility_image.h"
#include "scene/scene.h"

namespace hatchlight::mr {

class PlateCompositor {
 public:
  // `view_aspect`: the renderer's width / height; frames must have it (the plate is the view).
  PlateCompositor(const scene::Scene& scene, float view_aspect, DetectionParams params = {});

  // Throws std::invalid_argument naming what does not fit: a frame that is not 8-bit BGR, or
  // whose aspect differs from the view's by more than 1 %.
  scene::Plate composite(const cv::Mat& bgr, const reference::ReferenceLight& light);

  // Of the last composite(): the geometric estimate (255 = real shadow expected) and the
  // detection. For tests and the log.
  const cv::Mat& estimate() const { return estimate_; }
  const ShadowDetection& detection() const { return detection_; }

 private:
  void locate_real_surfaces(int width_px, int height_px);
  void estimate_real_shadows(const reference::ReferenceLight& light);

  scene::Scene real_scene_;       // the scene's real objects only
  std::vector<int> scene_index_;  // real_scene_ object → the scene's object index
  std::optional<reference::LightVisibility> real_casters_;  // their shadow rays' BVH, built once
  float view_aspect_;
  DetectionParams params_;
  cv::Mat real_object_;  // CV_32SC1, rows top to bottom: real_scene_ index or -1
  std::map<std::string, cv::Mat> material_regions_;   // CV_8UC1, 255 where the material is seen
  cv::Size estimate_size_;                            // the estimate's coarser grid
  std::vector<reference::SurfaceHit> estimate_hits_;  // on it, bottom row first
  std::optional<scene::LightPose> estimated_for_;     // the light estimate_ was made with
  cv::Mat estimate_;
  ShadowDetection detection_;
};

}  // namespace hatchlight::mr
