#pragma once
// One picture from a camera as every frame source hands it over: 8-bit BGR pixels (OpenCV's
// order; libcamera's RGB888 is the same bytes) and the CLOCK_MONOTONIC time it was exposed.
#include <cstdint>

#include <opencv2/core.hpp>

namespace hatchlight::camera {

struct CameraFrame {
  cv::Mat bgr;            // CV_8UC3; empty for a dropped frame
  std::int64_t t_ns = 0;  // CLOCK_MONOTONIC, ns
};

}  // namespace hatchlight::camera
