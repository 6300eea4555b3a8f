#pragma once
// Statistics of rendered ink that say whether hatching reads as pen lines: how alike the ink
// is to itself a displacement away (a tile's repeat shows as a peak at its period), and how
// long the ink's runs are along the strokes against how far apart they lie across them.
// Pure: on plain images (row-major, width x height), no GL.
#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

namespace hatchlight::testing {

struct InkImage {
  int width = 0;
  int height = 0;
  std::vector<float> ink;  // 0 paper ... 1 ink, [y * width + x]
  float at(int x, int y) const { return ink[std::size_t(y) * std::size_t(width) + x]; }
};

// Pearson correlation of the image with itself shifted by (dx, dy) pixels, over the pixels
// whose shifted partner is inside the image: 1 for an exact repeat, about 0 for none.
double normalised_autocorrelation(const InkImage& image, int dx, int dy);

// The largest normalised autocorrelation at the integer displacements within a pixel of
// `displacement_px` (a period on screen is not a whole number of pixels).
double peak_autocorrelation_near(const InkImage& image, glm::vec2 displacement_px);

struct InkRuns {
  double median_run_px = 0.0;    // of the inked runs along x (ink >= 0.5) inside the image
  double line_spacing_px = 0.0;  // pixels per run start along y: mean centre-to-centre
  std::size_t runs = 0;
};

// Runs along x (the hatch direction) and their spacing along y; runs that touch the left or
// right edge are not counted, their length is unknown.
InkRuns ink_runs_along_x(const InkImage& image);

}  // namespace hatchlight::testing
