#pragma once
// A scene file's [environment] table: the probe read (an equirectangular Radiance .hdr or PNG,
// or six PNG/.hdr cube faces), checked, and projected once onto nine SH coefficients.
//
//   [environment]
//   probe = "probes/window.hdr"    # relative to the scene file, or absolute
//   # probe = ["px.png", "nx.png", "py.png", "ny.png", "pz.png", "nz.png"]  (+x -x +y -y +z -z)
//   intensity = 1.0                # 0 .. 100
//   rotate_deg = 0.0               # about +y, as light.azimuth
//   irradiance_only = true         # false: the probe, hatched, is the backdrop
#include <string>

#include "control/util/toml_reader.h"
#include "scene/environment.h"

namespace hatchlight::scene {

// The most a probe image may be a side, and hold in all: 8192 x 4096 (a 400 MB float image).
inline constexpr int kMaxProbeSidePx = 8192;
inline constexpr long long kMaxProbeTexels = 8192LL * 4096LL;
// The backdrop's tone map (irradiance_only = false): a pen stroke is coarser than this.
inline constexpr int kBackdropWidthTexels = 256;
inline constexpr int kBackdropHeightTexels = 128;

// Reads the table; every error is a util::SourceError at its field's line, a probe's
// "environment.probe: PATH: message". Nothing is kept of a probe that fails.
Environment read_environment(const util::TomlReader& fields, const std::string& scene_path);

}  // namespace hatchlight::scene
