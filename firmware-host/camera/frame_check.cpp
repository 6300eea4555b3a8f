#include "camera/frame_check.h"

namespace hatchlight::camera {

std::optional<std::string> frame_problem(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.cols <= 0 || bgr.rows <= 0) return "empty frame (0×0)";
  if (bgr.dims != 2) return "frame has " + std::to_string(bgr.dims) + " dimensions, expected 2";
  if (bgr.type() != CV_8UC3) {
    return "frame has " + std::to_string(bgr.channels()) + " channel(s) of depth " +
           std::to_string(bgr.depth()) + ", expected 8-bit BGR (CV_8UC3)";
  }
  if (bgr.cols > kMaxFrameSidePx || bgr.rows > kMaxFrameSidePx) {
    return "frame " + std::to_string(bgr.cols) + "×" + std::to_string(bgr.rows) +
           " is larger than " + std::to_string(kMaxFrameSidePx) + " px per side";
  }
  return std::nullopt;
}

}  // namespace hatchlight::camera
