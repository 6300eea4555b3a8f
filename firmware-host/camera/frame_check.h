#pragma once
// Whether a frame handed over by a source can be tracked: a camera or decoder may deliver an
// empty, truncated or oddly typed picture, and the tracker must never read past one.
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace hatchlight::camera {

// Largest frame accepted, per side, in pixels (a 4K sensor's full size).
inline constexpr int kMaxFrameSidePx = 4096;

// nullopt when `bgr` is a usable CV_8UC3 picture, else what is wrong with it.
std::optional<std::string> frame_problem(const cv::Mat& bgr);

}  // namespace hatchlight::camera
