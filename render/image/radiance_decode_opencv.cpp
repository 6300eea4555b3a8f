// .hdr pixels through OpenCV imgcodecs (built where it was found).
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "image/radiance_hdr.h"

namespace hatchlight::image {

bool decodes_radiance_hdr() { return true; }

LinearRgbImage decode_radiance_hdr(const std::string& path, std::span<const uint8_t> bytes,
                                   int max_side_px, long long max_texels) {
  const RadianceSize size = checked_radiance_size(bytes, max_side_px, max_texels);
  cv::Mat bgr;
  try {
    bgr = cv::imread(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_COLOR);
  } catch (const cv::Exception&) {
    bgr = cv::Mat();
  }
  if (bgr.empty() || bgr.type() != CV_32FC3 || bgr.cols != size.width || bgr.rows != size.height) {
    throw ImageDecodeError("corrupt or truncated Radiance pixel data");
  }
  LinearRgbImage out{size.width, size.height,
                     std::vector<float>(size_t(size.width) * size_t(size.height) * 3)};
  for (int y = 0; y < size.height; ++y) {
    const cv::Vec3f* row = bgr.ptr<cv::Vec3f>(y);
    for (int x = 0; x < size.width; ++x) {
      float* texel = &out.rgb[(size_t(y) * size_t(size.width) + size_t(x)) * 3];
      texel[0] = row[x][2];
      texel[1] = row[x][1];
      texel[2] = row[x][0];
    }
  }
  return out;
}

}  // namespace hatchlight::image
