// Projective texture coordinates of the slide projector: the aim lands mid-slide, the frustum
// clips, and a point behind the projector gets none (where a naive divide would mirror).
#include <gtest/gtest.h>

#include "scene/gobo.h"
#include "scene/projector.h"

namespace hatchlight::scene {
namespace {

Projector looking_down_z() {
  Projector projector;
  projector.position_m = {0.0f, 0.0f, 0.0f};
  projector.target_m = {0.0f, 0.0f, -1.0f};
  projector.fov_y_deg = 60.0f;
  projector.aspect = 2.0f;
  return projector;
}

TEST(Projector, AimLandsMidSlide) {
  std::optional<glm::vec2> uv = projector_uv(looking_down_z(), {0.0f, 0.0f, -5.0f});
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x, 0.5f, 1e-5f);
  EXPECT_NEAR(uv->y, 0.5f, 1e-5f);
  // Up the slide: +y in the world is +v.
  std::optional<glm::vec2> above = projector_uv(looking_down_z(), {0.0f, 1.0f, -5.0f});
  ASSERT_TRUE(above);
  EXPECT_GT(above->y, 0.5f);
}

TEST(Projector, FrustumClips) {
  // tan(30 deg) * 5 = 2.89 m half height, twice that half width.
  EXPECT_TRUE(projector_uv(looking_down_z(), {5.5f, 2.8f, -5.0f}));
  EXPECT_FALSE(projector_uv(looking_down_z(), {0.0f, 3.0f, -5.0f}));
  EXPECT_FALSE(projector_uv(looking_down_z(), {6.0f, 0.0f, -5.0f}));
}

TEST(Projector, NothingBehindIt) {
  // Mirrored through the projector, this point would divide into the middle of the slide.
  EXPECT_FALSE(projector_uv(looking_down_z(), {0.0f, 0.0f, 5.0f}));
  EXPECT_FALSE(projector_uv(looking_down_z(), {0.5f, -0.3f, 0.0f}));
}

TEST(Gobo, WindowHasPanesAndBars) {
  const std::vector<uint8_t> window = gobo_image("window");
  const int n = kGoboSizeTexels;
  EXPECT_EQ(window[size_t(n / 4) * n + size_t(n / 4)], 255);  // a pane
  EXPECT_EQ(window[size_t(n / 2) * n + size_t(n / 4)], 0);    // the cross bar
  EXPECT_EQ(window[0], 0);                                    // the frame
  EXPECT_THROW(gobo_image("moon"), std::invalid_argument);
}

}  // namespace
}  // namespace hatchlight::scene
