// The hatching's per-pixel cache (npr/hatch_ink_cache.h: the tonal art map's texels, the
// normal and the outline mask, kept while the G-buffer is unchanged) draws the same picture,
// to the bit, as the first frame over a G-buffer, which reads the map, the G-buffer and the
// mask themselves: at the light it was made at and after the light moved, for a point and a
// directional light, outlines on.
#include <gtest/gtest.h>

#include "look_test_support.h"

namespace hatchlight::testing {
namespace {

size_t differing_pixels(const InkedFrame& a, const InkedFrame& b) {
  size_t count = 0;
  for (size_t i = 0; i + 3 < a.rgba.size(); i += 4) {
    count +=
        a.rgba[i] != b.rgba[i] || a.rgba[i + 1] != b.rgba[i + 1] || a.rgba[i + 2] != b.rgba[i + 2];
  }
  return count;
}

size_t inked_pixels(const InkedFrame& frame) {
  size_t count = 0;
  for (float tone : frame.tone) count += tone < 0.5f;
  return count;
}

void expect_cache_draws_the_map(const std::string& scene) {
  app::Exhibit exhibit = open_test_exhibit(
      scene, kWidth, kHeight, {"light.azimuth=35", "outline.enabled=true", "outline.width_px=2"});
  const InkedFrame from_map = read_frame(exhibit);  // a new G-buffer: drawn from the map
  exhibit.renderer->invalidate({.shading = true});
  const InkedFrame from_cache = read_frame(exhibit);  // the second over it: the cache
  ASSERT_EQ(from_map.rgba.size(), from_cache.rgba.size());
  ASSERT_GT(inked_pixels(from_map), from_map.tone.size() / 50) << scene << ": too little ink";
  EXPECT_EQ(differing_pixels(from_map, from_cache), 0u) << scene << ": at the light it was made at";

  apply(exhibit, {"light.azimuth=150"});
  const InkedFrame moved = read_frame(exhibit);  // the cache, with the light moved
  EXPECT_GT(differing_pixels(moved, from_cache), from_map.tone.size() / 100)
      << scene << ": the light moved, the ink should have";
  exhibit.renderer->invalidate({.gbuffer = true});
  const InkedFrame moved_from_map = read_frame(exhibit);
  EXPECT_EQ(differing_pixels(moved, moved_from_map), 0u) << scene << ": after the light moved";
}

TEST(InkCache, SamePictureAsTheMapPointLight) { expect_cache_draws_the_map("default"); }

TEST(InkCache, SamePictureAsTheMapDirectionalLight) {
  expect_cache_draws_the_map(std::string(HATCHLIGHT_SOURCE_DIR) +
                             "/config/scenes/hard/directional_knot.toml");
}

}  // namespace
}  // namespace hatchlight::testing
