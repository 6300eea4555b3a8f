// Writes the environment probes the shipped scenes use (config/probes/), all made here:
//   window_east.png  a dim room (walls, a darker floor) with a bright window on +x
//   sun.hdr          black but for one very bright texel (a hard case)
//   black.png        all black (a hard case: must render as no probe)
// 64 x 32 equirectangular texels (scene/radiance_probe.h's layout: column u = azimuth from +z
// towards +x, row v = angle from +y). Run: make_probes OUT_DIR (build target make_probes).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "image/colour_space.h"
#include "image/image_files.h"

namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 32;

// Linear RGB per texel (rows top to bottom) → an 8-bit sRGB PNG through the project's writer.
void write_png(const std::string& path, const std::vector<glm::vec3>& linear) {
  std::vector<uint8_t> rgba(size_t(kWidth) * kHeight * 4, 255);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const glm::vec3& texel = linear[size_t(y) * kWidth + size_t(x)];
      uint8_t* out = &rgba[(size_t(kHeight - 1 - y) * kWidth + size_t(x)) * 4];  // bottom up
      for (int c = 0; c < 3; ++c) {
        out[c] = uint8_t(std::lround(255.0f * hatchlight::image::linear_to_srgb(texel[c])));
      }
    }
  }
  hatchlight::image::write_file_atomically(
      path, hatchlight::image::encode_png_rgb(rgba, kWidth, kHeight));
}

void write_hdr(const std::string& path, const std::vector<glm::vec3>& linear) {
  cv::Mat bgr(kHeight, kWidth, CV_32FC3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const glm::vec3& texel = linear[size_t(y) * kWidth + size_t(x)];
      bgr.at<cv::Vec3f>(y, x) = cv::Vec3f(texel.b, texel.g, texel.r);
    }
  }
  if (!cv::imwrite(path, bgr)) throw std::runtime_error(path + ": not written");
}

// Azimuth (degrees from +z towards +x) and polar angle (from +y) of a texel's centre.
glm::vec2 texel_angles_deg(int x, int y) {
  return {(float(x) + 0.5f) / kWidth * 360.0f, (float(y) + 0.5f) / kHeight * 180.0f};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_probes OUT_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::vector<glm::vec3> window(size_t(kWidth) * kHeight), sun(window.size()),
      black(window.size(), glm::vec3(0.0f));
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const glm::vec2 angles = texel_angles_deg(x, y);
      const size_t i = size_t(y) * kWidth + size_t(x);
      // Warm walls, a darker floor below the horizon, a white window on +x (azimuth 90°).
      window[i] = angles.y < 90.0f ? glm::vec3(0.12f, 0.11f, 0.10f) : glm::vec3(0.05f);
      if (std::abs(angles.x - 90.0f) < 30.0f && angles.y > 50.0f && angles.y < 95.0f)
        window[i] = glm::vec3(1.0f);
    }
  }
  // The sun: one texel, azimuth ~90° (+x), ~30° above the horizon.
  sun[size_t(10) * kWidth + size_t(16)] = glm::vec3(150.0f, 145.0f, 135.0f);
  write_png(dir + "/window_east.png", window);
  write_hdr(dir + "/sun.hdr", sun);
  write_png(dir + "/black.png", black);
  return 0;
}
