// Frames as a camera or decoder might hand them over: the first 4 bytes give width, height
// (1..64 each), channel count (1..4) and depth (8U or 16U); the rest fills the pixels. A frame
// that frame_problem rejects must never reach the tracker; one it accepts must track without
// crashing, whatever its content.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <opencv2/core.hpp>

#include "camera/flashlight_tracker.h"
#include "camera/frame_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 4) return 0;
  const int width = 1 + data[0] % 64;
  const int height = 1 + data[1] % 64;
  const int channels = 1 + data[2] % 4;
  const int depth = data[3] % 2 == 0 ? CV_8U : CV_16U;
  cv::Mat frame(height, width, CV_MAKETYPE(depth, channels), cv::Scalar::all(0));
  const std::size_t bytes = frame.total() * frame.elemSize();
  std::memcpy(frame.data, data + 4, std::min(bytes, size - 4));
  if (hatchlight::camera::frame_problem(frame)) return 0;
  hatchlight::camera::TrackerConfig config;
  config.min_area_px = 1;
  hatchlight::camera::FlashlightTracker tracker(config);
  for (std::int64_t t = 1; t <= 3; ++t) tracker.process(frame, t * 33'000'000);
  return 0;
}
