#pragma once
// Copying one RGB888 plane out of a mapped dmabuf into a BGR frame, with every bound checked
// against what the driver said: the plane starts `offset` bytes into the mapping, is `length`
// bytes long, `bytes_used` of them hold this frame, rows are `stride` bytes apart. libcamera's
// RGB888 is B, G, R in memory, which is OpenCV's BGR: the bytes are copied as they are. Pure,
// so the arithmetic is tested without a camera.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace hatchlight::camera {

struct PlaneLayout {
  std::size_t offset = 0;      // bytes from the start of the mapping
  std::size_t length = 0;      // bytes of the plane
  std::size_t bytes_used = 0;  // bytes of this frame within the plane
  int width_px = 0;
  int height_px = 0;
  std::size_t stride_bytes = 0;
};

// The frame, or nullopt with `error` saying which bound the layout breaks.
std::optional<cv::Mat> copy_rgb888_plane(const std::uint8_t* mapping, std::size_t mapping_length,
                                         const PlaneLayout& layout, std::string& error);

}  // namespace hatchlight::camera
