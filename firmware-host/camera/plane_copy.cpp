#include "camera/plane_copy.h"

namespace hatchlight::camera {

std::optional<cv::Mat> copy_rgb888_plane(const std::uint8_t* mapping, std::size_t mapping_length,
                                         const PlaneLayout& layout, std::string& error) {
  const std::size_t row_bytes = static_cast<std::size_t>(layout.width_px) * 3;
  if (layout.width_px <= 0 || layout.height_px <= 0) {
    error =
        "frame size " + std::to_string(layout.width_px) + "x" + std::to_string(layout.height_px);
    return std::nullopt;
  }
  if (layout.stride_bytes < row_bytes) {
    error = "stride " + std::to_string(layout.stride_bytes) + " B is shorter than a row (" +
            std::to_string(row_bytes) + " B)";
    return std::nullopt;
  }
  const std::size_t needed =
      layout.stride_bytes * static_cast<std::size_t>(layout.height_px - 1) + row_bytes;
  if (layout.length < needed || layout.bytes_used < needed) {
    error = "plane holds " + std::to_string(std::min(layout.length, layout.bytes_used)) + " B, a " +
            std::to_string(layout.width_px) + "x" + std::to_string(layout.height_px) +
            " RGB888 frame needs " + std::to_string(needed) + " B";
    return std::nullopt;
  }
  if (mapping == nullptr || layout.offset > mapping_length ||
      layout.length > mapping_length - layout.offset) {
    error = "plane at offset " + std::to_string(layout.offset) + " (+" +
            std::to_string(layout.length) + " B) lies outside its " +
            std::to_string(mapping_length) + " B buffer";
    return std::nullopt;
  }
  const cv::Mat view(layout.height_px, layout.width_px, CV_8UC3,
                     const_cast<std::uint8_t*>(mapping + layout.offset), layout.stride_bytes);
  return view.clone();
}

}  // namespace hatchlight::camera
