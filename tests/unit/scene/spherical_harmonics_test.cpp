// Nine-coefficient irradiance (Ramamoorthi & Hanrahan 2001) against dense quadrature of the
// same probe: E(n) = sum over texels of L max(n . w, 0) dw, exact for the texels given, over a
// grid of normals. Synthetic probes made here: a sky gradient with a bright window, a single
// very bright texel (the sun: SH rings, so only its mean is bounded), all black.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "scene/radiance_probe.h"
#include "scene/spherical_harmonics.h"

namespace hatchlight::scene {
namespace {

constexpr double kPi = std::numbers::pi;

RadianceProbe equirect(int width, int height) {
  return {ProbeLayout::Equirect, width, height,
          std::vector<glm::vec3>(size_t(width) * size_t(height), glm::vec3(0.0f))};
}

// A sky brighter overhead, a dim floor, and a window (radiance `window`) on +x (or at another
// azimuth from +z towards +x).
RadianceProbe window_sky(float window = 4.0f, float azimuth_deg = 90.0f) {
  RadianceProbe probe = equirect(128, 64);
  for (size_t i = 0; i < probe.texel_count(); ++i) {
    const glm::vec3 d = texel_direction(probe, i);
    probe.radiance[i] = d.y > 0.0f ? glm::vec3(0.3f, 0.4f, 0.6f) * (0.5f + 0.5f * d.y)
                                   : glm::vec3(0.05f, 0.04f, 0.03f);
    const float off_deg = std::remainder(glm::degrees(std::atan2(d.x, d.z)) - azimuth_deg, 360.0f);
    if (std::abs(off_deg) < 25.0f && std::abs(d.y) < 0.4f) probe.radiance[i] = glm::vec3(window);
  }
  return probe;
}

// Black but one texel of radiance 5000 (a sun about 0.5° across would be brighter still).
RadianceProbe sun() {
  RadianceProbe probe = equirect(128, 64);
  probe.radiance[size_t(20) * 128 + 40] = glm::vec3(5000.0f);
  return probe;
}

// The quadrature's E: each texel's luminance x solid angle, at its direction.
struct LuminanceTexels {
  std::vector<glm::vec3> directions;
  std::vector<double> weighted;  // luminance x sr
};

LuminanceTexels luminance_texels(const RadianceProbe& probe) {
  LuminanceTexels texels;
  for (size_t i = 0; i < probe.texel_count(); ++i) {
    if (radiance_luminance(probe.radiance[i]) == 0.0f) continue;
    texels.directions.push_back(texel_direction(probe, i));
    texels.weighted.push_back(double(radiance_luminance(probe.radiance[i])) *
                              texel_solid_angle_sr(probe, i));
  }
  return texels;
}

double exact_irradiance(const LuminanceTexels& texels, const glm::vec3& n) {
  double sum = 0.0;
  for (size_t i = 0; i < texels.weighted.size(); ++i) {
    sum += texels.weighted[i] * std::max(double(glm::dot(n, texels.directions[i])), 0.0);
  }
  return sum;
}

// 16 polar rows x 32 azimuths of normals, evenly spread in angle.
std::vector<glm::vec3> normal_grid() {
  std::vector<glm::vec3> normals;
  for (int row = 0; row < 16; ++row) {
    for (int column = 0; column < 32; ++column) {
      const double polar = kPi * (row + 0.5) / 16.0, azimuth = 2.0 * kPi * column / 32.0;
      normals.emplace_back(std::sin(polar) * std::sin(azimuth), std::cos(polar),
                           std::sin(polar) * std::cos(azimuth));
    }
  }
  return normals;
}

struct IrradianceError {
  double mean = 0.0;           // |E_sh - E| / E over the normals with E >= 1 % of the peak
  double worst = 0.0;          // the same, the largest
  double worst_of_peak = 0.0;  // |E_sh - E| / the peak E, over every normal
  size_t compared = 0;         // normals in mean and worst
};

// The luminance of E, over the normal grid (the SH's E clamped at 0, as drawn).
IrradianceError compare(const RadianceProbe& probe, const char* name) {
  const ShCoefficients sh = project_onto_sh(probe, 0.0f);
  const std::vector<glm::vec3> normals = normal_grid();
  const LuminanceTexels texels = luminance_texels(probe);
  std::vector<double> exact, approximate;
  for (const glm::vec3& n : normals) {
    exact.push_back(exact_irradiance(texels, n));
    approximate.push_back(std::max(double(radiance_luminance(sh_irradiance(sh, n))), 0.0));
  }
  const double peak = *std::max_element(exact.begin(), exact.end());
  IrradianceError error;
  for (size_t i = 0; i < normals.size(); ++i) {
    const double difference = std::abs(approximate[i] - exact[i]);
    error.worst_of_peak = std::max(error.worst_of_peak, difference / peak);
    if (exact[i] < 0.01 * peak) continue;
    error.mean += difference / exact[i];
    error.worst = std::max(error.worst, difference / exact[i]);
    ++error.compared;
  }
  error.mean /= double(std::max<size_t>(error.compared, 1));
  std::printf(
      "%s: SH irradiance vs quadrature, %zu normals (%zu with E >= 1 %% of peak): relative "
      "error mean %.2f %%, worst %.2f %%; worst of peak %.2f %%\n",
      name, normals.size(), error.compared, 100.0 * error.mean, 100.0 * error.worst,
      100.0 * error.worst_of_peak);
  return error;
}

TEST(SphericalHarmonics, SolidAnglesCoverTheSphere) {
  for (const RadianceProbe& probe :
       {equirect(64, 32),
        RadianceProbe{ProbeLayout::Cube, 16, 16, std::vector<glm::vec3>(6 * 16 * 16)}}) {
    double total = 0.0;
    for (size_t i = 0; i < probe.texel_count(); ++i) total += texel_solid_angle_sr(probe, i);
    EXPECT_NEAR(total, 4.0 * kPi, 1e-9);
  }
}

TEST(SphericalHarmonics, TexelsAreFoundByTheirOwnDirection) {
  for (const RadianceProbe& probe :
       {equirect(64, 32), RadianceProbe{ProbeLayout::Cube, 8, 8, std::vector<glm::vec3>(6 * 64)}}) {
    for (size_t i = 0; i < probe.texel_count(); ++i) {
      ASSERT_EQ(texel_towards(probe, texel_direction(probe, i)), i);
    }
  }
}

TEST(SphericalHarmonics, UniformRadianceGivesPiEverywhere) {
  RadianceProbe probe = equirect(256, 128);
  std::fill(probe.radiance.begin(), probe.radiance.end(), glm::vec3(1.0f, 0.5f, 2.0f));
  const ShCoefficients sh = project_onto_sh(probe, 37.0f);
  for (const glm::vec3& n : normal_grid()) {
    const glm::vec3 e = sh_irradiance(sh, n);
    // 1e-4: the texels' centres stand for their areas.
    EXPECT_NEAR(e.r, kPi, 1e-4 * kPi);
    EXPECT_NEAR(e.g, 0.5 * kPi, 1e-4 * kPi);
    EXPECT_NEAR(e.b, 2.0 * kPi, 1e-4 * kPi);
  }
}

// Radiance of bands 0 to 2 only (a square of a linear function: every one of the nine terms)
// has its irradiance in those bands too, so nine coefficients hold it exactly, up to the
// quadrature's own error: every constant c1..c5 counts here.
TEST(SphericalHarmonics, SecondOrderRadianceIsExact) {
  RadianceProbe probe = equirect(256, 128);
  for (size_t i = 0; i < probe.texel_count(); ++i) {
    const glm::vec3 d = texel_direction(probe, i);
    const float a = 1.0f + 0.5f * d.x + 0.3f * d.y - 0.6f * d.z;
    const float b = 0.4f - 0.2f * d.x + 0.7f * d.y + 0.3f * d.z;
    probe.radiance[i] = glm::vec3(a * a, b * b, a * b + 1.5f);
  }
  const IrradianceError error = compare(probe, "bands 0-2 only");
  // Measured: under 0.005 %; any constant 1 % off gives 0.03 % or more.
  EXPECT_LT(error.worst, 2e-4);
}

// Measured here: 0.79 % mean, 4.8 % worst (R&H report about 1 % mean for typical probes).
TEST(SphericalHarmonics, SkyWithinAPercent) {
  const IrradianceError error = compare(window_sky(0.0f), "sky without the window");
  EXPECT_LT(error.mean, 0.012);
  EXPECT_LT(error.worst, 0.07);
}

// A window as bright as the sky overhead, then four times that: the brighter and smaller a
// source, the more order-2 SH misses (3.3 % of the peak for the bright one). Any of c1..c5 off
// by 5 % fails these.
TEST(SphericalHarmonics, WindowSkyWithinAFewPercent) {
  const IrradianceError dim = compare(window_sky(1.0f), "sky with a dim window");
  EXPECT_LT(dim.mean, 0.03);
  EXPECT_LT(dim.worst, 0.10);
  const IrradianceError bright = compare(window_sky(), "sky with a bright window");
  EXPECT_LT(bright.mean, 0.09);
  EXPECT_LT(bright.worst_of_peak, 0.045);
  // On +z, where the basis' z terms (c3, c5) carry it.
  const IrradianceError on_z = compare(window_sky(1.0f, 30.0f), "sky with a dim window at 30 deg");
  EXPECT_LT(on_z.mean, 0.03);
  EXPECT_LT(on_z.worst, 0.10);
}

TEST(SphericalHarmonics, SingleBrightTexelRingsButItsMeanIsBounded) {
  const IrradianceError error = compare(sun(), "single bright texel");
  // Half the normals face away from the texel (E = 0 there; the SH rings): the relative error
  // is taken where the texel shines, and only its mean is bounded, with the error against
  // the peak (R&H: about 9 % at most for a point source). Measured: 24 % mean, 8.9 % of peak.
  EXPECT_LT(error.mean, 0.35);
  EXPECT_LT(error.worst_of_peak, 0.11);
}

TEST(SphericalHarmonics, BlackProbeGivesExactlyNothing) {
  const ShCoefficients sh = project_onto_sh(equirect(64, 32), 12.0f);
  for (const glm::vec3& coefficient : sh) EXPECT_EQ(coefficient, glm::vec3(0.0f));
  for (const glm::vec3& n : normal_grid()) EXPECT_EQ(sh_irradiance(sh, n), glm::vec3(0.0f));
}

TEST(SphericalHarmonics, CubeAndEquirectOfOneSkyAgree) {
  // The same sky through both layouts: each texel's radiance from its own direction.
  const auto sky = [](const glm::vec3& d) {
    return glm::vec3(0.2f) + glm::vec3(0.8f, 0.4f, 0.1f) * std::max(d.x, 0.0f) +
           glm::vec3(0.0f, 0.3f, 0.6f) * std::max(d.y, 0.0f);
  };
  RadianceProbe flat = equirect(256, 128);
  RadianceProbe cube{ProbeLayout::Cube, 64, 64, std::vector<glm::vec3>(6 * 64 * 64)};
  for (RadianceProbe* probe : {&flat, &cube}) {
    for (size_t i = 0; i < probe->texel_count(); ++i)
      probe->radiance[i] = sky(texel_direction(*probe, i));
  }
  const ShCoefficients a = project_onto_sh(flat, 0.0f), b = project_onto_sh(cube, 0.0f);
  for (size_t i = 0; i < a.size(); ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a[i][c], b[i][c], 2e-3) << "L" << i << " channel " << c;
  }
}

TEST(SphericalHarmonics, RotationTurnsTheWindowAboutUp) {
  // The window on +x, turned by 90° (as azimuth: +z towards +x), faces -z.
  const ShCoefficients sh = project_onto_sh(window_sky(), 90.0f);
  const auto lum = [&](glm::vec3 n) { return radiance_luminance(sh_irradiance(sh, n)); };
  EXPECT_GT(lum({0, 0, -1}), 2.0f * lum({0, 0, 1}));
  EXPECT_GT(lum({0, 0, -1}), 2.0f * lum({1, 0, 0}));
}

}  // namespace
}  // namespace hatchlight::scene
