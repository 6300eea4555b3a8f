#include "hard_model_files.h"

#include <cmath>
#include <cstdint>
#include <filesystem>

#include <unistd.h>

#include "../unit/scene/model_test_files.h"

namespace hatchlight::testing {
namespace {

constexpr float kScanRadiusMm = 450.0f;
constexpr float kScanPi = 3.14159265358979f;

// The surface at polar angle theta (from +z) and azimuth phi, in millimetres, base at z = 0.
glm::vec3 bumpy_point_mm(float theta, float phi) {
  // Zero at the poles (sin(n theta)), so the surface meets them smoothly.
  const float bumps = 0.05f * std::sin(6.0f * theta) * std::cos(5.0f * phi) +
                      0.03f * std::sin(11.0f * theta) * std::cos(9.0f * phi + 1.0f);
  const float r = kScanRadiusMm * (1.0f + bumps);
  return {r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
          kScanRadiusMm * 1.1f + r * std::cos(theta)};
}

}  // namespace

void write_bumpy_scan_stl(const std::string& path) {
  // Vertex 0 and 1 the poles, exactly, once each (computed per azimuth they would differ in the
  // last bits and leave the scan open there); then each inner ring's kBumpyScanAround points.
  test::TestTriangles scan;
  scan.positions = {{0.0f, 0.0f, kScanRadiusMm * 2.1f}, {0.0f, 0.0f, kScanRadiusMm * 0.1f}};
  for (int ring = 1; ring < kBumpyScanRings; ++ring) {
    for (int a = 0; a < kBumpyScanAround; ++a) {
      scan.positions.push_back(bumpy_point_mm(float(ring) / kBumpyScanRings * kScanPi,
                                              float(a) / kBumpyScanAround * 2.0f * kScanPi));
    }
  }
  auto at = [](int ring, int a) -> std::uint32_t {
    if (ring == 0) return 0;
    if (ring == kBumpyScanRings) return 1;
    return std::uint32_t(2 + (ring - 1) * kBumpyScanAround + a % kBumpyScanAround);
  };
  // Counter-clockwise seen from outside (+z up, right-handed), as STL asks.
  for (int ring = 0; ring < kBumpyScanRings; ++ring) {
    for (int a = 0; a < kBumpyScanAround; ++a) {
      if (ring != 0)
        scan.indices.insert(scan.indices.end(), {at(ring, a), at(ring + 1, a), at(ring, a + 1)});
      if (ring != kBumpyScanRings - 1) {
        scan.indices.insert(scan.indices.end(),
                            {at(ring, a + 1), at(ring + 1, a), at(ring + 1, a + 1)});
      }
    }
  }
  // Written whole, then renamed: the _gles30 twin may be reading the same file meanwhile.
  const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
  test::write_binary_stl(temporary, scan);
  std::filesystem::rename(temporary, path);
}

}  // namespace hatchlight::testing
