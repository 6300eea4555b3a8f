#include "scene/radiance_probe.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "image/colour_space.h"

namespace hatchlight::scene {
namespace {

constexpr double kPi = std::numbers::pi;

// A cube face's (s, t) in [-1, 1] to its direction (OpenGL's table, inverted).
glm::vec3 cube_face_direction(int face, float s, float t) {
  switch (face) {
    case 0:
      return {1.0f, -t, -s};
    case 1:
      return {-1.0f, -t, s};
    case 2:
      return {s, 1.0f, t};
    case 3:
      return {s, -1.0f, -t};
    case 4:
      return {s, -t, 1.0f};
    default:
      return {-s, -t, -1.0f};
  }
}

// The solid angle of the face region from (0, 0) to (s, t), at unit distance (Driscoll's).
double cube_corner_area(double s, double t) {
  return std::atan2(s * t, std::sqrt(s * s + t * t + 1.0));
}

}  // namespace

glm::vec3 texel_direction(const RadianceProbe& probe, size_t index) {
  if (probe.layout == ProbeLayout::Equirect) {
    const size_t x = index % size_t(probe.width), y = index / size_t(probe.width);
    const double azimuth = 2.0 * kPi * (double(x) + 0.5) / probe.width;
    const double polar = kPi * (double(y) + 0.5) / probe.height;
    return glm::vec3(glm::dvec3(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                                std::sin(polar) * std::cos(azimuth)));
  }
  const size_t side = size_t(probe.width), per_face = side * side;
  const int face = int(index / per_face);
  const size_t in_face = index % per_face;
  const float s = (float(in_face % side) + 0.5f) / float(side) * 2.0f - 1.0f;
  const float t = (float(in_face / side) + 0.5f) / float(side) * 2.0f - 1.0f;
  return glm::normalize(cube_face_direction(face, s, t));
}

double texel_solid_angle_sr(const RadianceProbe& probe, size_t index) {
  if (probe.layout == ProbeLayout::Equirect) {
    const size_t y = index / size_t(probe.width);
    const double top = kPi * double(y) / probe.height, bottom = kPi * double(y + 1) / probe.height;
    return 2.0 * kPi / probe.width * (std::cos(top) - std::cos(bottom));
  }
  const size_t side = size_t(probe.width), in_face = index % (side * side);
  const double step = 2.0 / double(side);
  const double s0 = -1.0 + step * double(in_face % side), t0 = -1.0 + step * double(in_face / side);
  const double s1 = s0 + step, t1 = t0 + step;
  return cube_corner_area(s0, t0) - cube_corner_area(s0, t1) - cube_corner_area(s1, t0) +
         cube_corner_area(s1, t1);
}

size_t texel_towards(const RadianceProbe& probe, const glm::vec3& d) {
  if (probe.layout == ProbeLayout::Equirect) {
    double azimuth = std::atan2(double(d.x), double(d.z));
    if (azimuth < 0.0) azimuth += 2.0 * kPi;
    const double polar = std::acos(std::clamp(double(d.y), -1.0, 1.0));
    const size_t x = std::min(size_t(azimuth / (2.0 * kPi) * probe.width), size_t(probe.width - 1));
    const size_t y = std::min(size_t(polar / kPi * probe.height), size_t(probe.height - 1));
    return y * size_t(probe.width) + x;
  }
  // OpenGL's face selection: the major axis, then (sc, tc) / |ma|.
  const glm::vec3 a = glm::abs(d);
  int face = 0;
  float sc = 0.0f, tc = 0.0f, ma = 1.0f;
  if (a.x >= a.y && a.x >= a.z) {
    face = d.x > 0.0f ? 0 : 1;
    sc = d.x > 0.0f ? -d.z : d.z, tc = -d.y, ma = a.x;
  } else if (a.y >= a.z) {
    face = d.y > 0.0f ? 2 : 3;
    sc = d.x, tc = d.y > 0.0f ? d.z : -d.z, ma = a.y;
  } else {
    face = d.z > 0.0f ? 4 : 5;
    sc = d.z > 0.0f ? d.x : -d.x, tc = -d.y, ma = a.z;
  }
  const int side = probe.width;
  const auto texel = [&](float c) {
    return std::clamp(int((c / ma * 0.5f + 0.5f) * float(side)), 0, side - 1);
  };
  return size_t(face) * size_t(side) * size_t(side) + size_t(texel(tc)) * size_t(side) +
         size_t(texel(sc));
}

glm::mat3 probe_to_world(float rotate_deg) {
  const float c = std::cos(glm::radians(rotate_deg)), s = std::sin(glm::radians(rotate_deg));
  // Columns: where the probe's x, y, z go (x' = x cos + z sin, z' = -x sin + z cos).
  return glm::mat3(glm::vec3(c, 0.0f, -s), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(s, 0.0f, c));
}

ShCoefficients project_onto_sh(const RadianceProbe& probe, float rotate_deg) {
  const glm::mat3 to_world = probe_to_world(rotate_deg);
  ShProjection projection;
  for (size_t i = 0; i < probe.texel_count(); ++i) {
    projection.add(to_world * texel_direction(probe, i), probe.radiance[i],
                   texel_solid_angle_sr(probe, i));
  }
  return projection.coefficients();
}

}  // namespace hatchlight::scene

namespace hatchlight::scene {
namespace {

const char* const kCubeFaceNames[6] = {"+x", "-x", "+y", "-y", "+z", "-z"};

}  // namespace

float radiance_luminance(const glm::vec3& rgb) {
  return image::rec709_luminance(rgb.r, rgb.g, rgb.b);
}

std::string find_bad_radiance(const RadianceProbe& probe) {
  for (size_t i = 0; i < probe.texel_count(); ++i) {
    const glm::vec3& texel = probe.radiance[i];
    const char* what = nullptr;
    for (int c = 0; c < 3 && what == nullptr; ++c) {
      if (std::isnan(texel[c])) {
        what = "NaN";
      } else if (std::isinf(texel[c])) {
        what = "infinite";
      } else if (texel[c] < 0.0f) {
        what = "negative";
      } else if (texel[c] > kMaxProbeRadiance) {
        what = "brighter than 10^12 (garbage)";
      }
    }
    if (what == nullptr) continue;
    const size_t per_image = size_t(probe.width) * size_t(probe.height);
    const size_t in_image = i % per_image;
    std::string where = "texel (" + std::to_string(in_image % size_t(probe.width)) + ", " +
                        std::to_string(in_image / size_t(probe.width)) + ")";
    if (probe.layout == ProbeLayout::Cube)
      where += std::string(" of face ") + kCubeFaceNames[i / per_image];
    return where + " is " + what;
  }
  return {};
}

std::vector<uint8_t> backdrop_tone(const RadianceProbe& probe, float rotate_deg, float intensity,
                                   int width, int height) {
  const glm::mat3 to_probe = glm::transpose(probe_to_world(rotate_deg));
  const RadianceProbe grid{ProbeLayout::Equirect, width, height, {}};
  std::vector<uint8_t> tone(size_t(width) * size_t(height));
  for (size_t i = 0; i < tone.size(); ++i) {
    const glm::vec3 radiance =
        probe.radiance[texel_towards(probe, to_probe * texel_direction(grid, i))];
    tone[i] = uint8_t(std::min(intensity * radiance_luminance(radiance), 1.0f) * 255.0f + 0.5f);
  }
  return tone;
}

}  // namespace hatchlight::scene
