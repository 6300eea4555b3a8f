#pragma once
// Model files the hard cases need that no shared mesh covers, written from code at test time
// into the build tree (the repository holds no model files): see hard_models/*.toml.
#include <string>

namespace hatchlight::testing {

// A scan as scanners deliver it: binary STL (each corner written once per facet, so the import
// must weld), millimetres, +z up, its base on the turntable at z = 0. A closed bumpy sphere
// about 900 mm across (radius 450 mm ± 8 %), 2 · kBumpyScanAround · (kBumpyScanRings − 1)
// triangles. Replaced atomically: tests running at once may write and read the same path.
inline constexpr int kBumpyScanRings = 40, kBumpyScanAround = 80;
void write_bumpy_scan_stl(const std::string& path);

}  // namespace hatchlight::testing
