#include "view/screen_bounds.h"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace hatchlight::view {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

glm::mat4 camera(const glm::vec3& eye, const glm::vec3& target) {
  return glm::perspective(glm::radians(38.0f), float(kWidth) / float(kHeight), 0.5f, 40.0f) *
         glm::lookAt(eye, target, glm::vec3(0, 1, 0));
}

TEST(ScreenBounds, BoxAtTheCentreProjectsAroundTheCentre) {
  glm::mat4 vp = camera({0, 0, 10}, {0, 0, 0});
  ScreenRect r = project_box_to_screen({-1, -1, -1}, {1, 1, 1}, vp, kWidth, kHeight, 0);
  EXPECT_FALSE(r.empty());
  EXPECT_NEAR(r.x0 + r.x1, kWidth, 2);
  EXPECT_NEAR(r.y0 + r.y1, kHeight, 2);
  EXPECT_LT(r.width(), kWidth / 2);
  EXPECT_GT(r.width(), 50);
}

TEST(ScreenBounds, EveryProjectedPointOfTheBoxIsInside) {
  glm::mat4 vp = camera({0, 5.2f, 9}, {0, 0.9f, 0});
  glm::vec3 lo(-0.3f, 0.5f, -1.0f), hi(1.2f, 2.0f, 0.7f);
  ScreenRect r = project_box_to_screen(lo, hi, vp, kWidth, kHeight, 0);
  for (int i = 0; i <= 10; ++i) {
    for (int j = 0; j <= 10; ++j) {
      for (int k = 0; k <= 10; ++k) {
        glm::vec3 p = lo + (hi - lo) * glm::vec3(i, j, k) / 10.0f;
        glm::vec4 c = vp * glm::vec4(p, 1.0f);
        float x = (c.x / c.w * 0.5f + 0.5f) * kWidth, y = (c.y / c.w * 0.5f + 0.5f) * kHeight;
        EXPECT_GE(x, float(r.x0));
        EXPECT_LE(x, float(r.x1));
        EXPECT_GE(y, float(r.y0));
        EXPECT_LE(y, float(r.y1));
      }
    }
  }
}

TEST(ScreenBounds, MarginGrowsAndScreenClamps) {
  glm::mat4 vp = camera({0, 0, 10}, {0, 0, 0});
  ScreenRect tight = project_box_to_screen({-1, -1, -1}, {1, 1, 1}, vp, kWidth, kHeight, 0);
  ScreenRect loose = project_box_to_screen({-1, -1, -1}, {1, 1, 1}, vp, kWidth, kHeight, 3);
  EXPECT_EQ(loose.x0, tight.x0 - 3);
  EXPECT_EQ(loose.y1, tight.y1 + 3);
  // A box larger than the view is the whole screen, not more.
  ScreenRect huge = project_box_to_screen({-50, -50, -1}, {50, 50, 1}, vp, kWidth, kHeight);
  EXPECT_EQ(huge, full_screen(kWidth, kHeight));
}

TEST(ScreenBounds, CornerBehindTheCameraFallsBackToFullScreen) {
  glm::mat4 vp = camera({0, 0, 10}, {0, 0, 0});
  // Spans the camera plane: projecting the corners alone would give a wrong, small rect.
  ScreenRect r = project_box_to_screen({-1, -1, 5}, {1, 1, 12}, vp, kWidth, kHeight);
  EXPECT_EQ(r, full_screen(kWidth, kHeight));
}

TEST(ScreenBounds, BoxOffScreenIsEmpty) {
  glm::mat4 vp = camera({0, 0, 10}, {0, 0, 0});
  ScreenRect r = project_box_to_screen({30, -1, -1}, {32, 1, 1}, vp, kWidth, kHeight);
  EXPECT_TRUE(r.empty());
}

TEST(ScreenBounds, IntersectIsCommutativeAndEmptyWhenDisjoint) {
  ScreenRect a{0, 0, 100, 100}, b{50, 60, 200, 80};
  EXPECT_EQ(intersect(a, b), (ScreenRect{50, 60, 100, 80}));
  EXPECT_EQ(intersect(a, b), intersect(b, a));
  EXPECT_TRUE(intersect(a, ScreenRect{100, 0, 150, 100}).empty());
}

TEST(ScreenBounds, FrustumCornersAreTheNearAndFarPlanes) {
  glm::mat4 proj = glm::perspective(glm::radians(60.0f), 1.0f, 1.0f, 10.0f);
  glm::mat4 view = glm::lookAt(glm::vec3(0, 5, 0), glm::vec3(0, 0, 0), glm::vec3(1, 0, 0));
  auto corners = frustum_corners(proj * view);
  for (int i = 0; i < 8; ++i) {
    float depth = 5.0f - corners[size_t(i)].y;  // distance along the view axis (-y)
    EXPECT_NEAR(depth, (i & 4) ? 10.0f : 1.0f, 1e-3f) << i;
  }
}

TEST(ScreenBounds, LightFrustumSeenFromTheCameraCoversWhatItContains) {
  // A point inside a light frustum projects inside the frustum's screen rect.
  glm::mat4 cam = camera({0, 5.2f, 9}, {0, 0.9f, 0});
  glm::mat4 light = glm::perspective(glm::radians(40.0f), 1.0f, 3.0f, 12.0f) *
                    glm::lookAt(glm::vec3(3, 6, 2), glm::vec3(0, 1.9f, 0), glm::vec3(0, 1, 0));
  ScreenRect r = project_to_screen(frustum_corners(light), cam, kWidth, kHeight, 0);
  glm::mat4 inverse = glm::inverse(light);
  for (float x = -1; x <= 1; x += 0.25f) {
    for (float y = -1; y <= 1; y += 0.25f) {
      for (float z = -1; z <= 1; z += 0.25f) {
        glm::vec4 w = inverse * glm::vec4(x, y, z, 1);
        glm::vec4 c = cam * glm::vec4(glm::vec3(w) / w.w, 1.0f);
        if (c.w <= 0.0f) continue;
        float sx = (c.x / c.w * 0.5f + 0.5f) * kWidth, sy = (c.y / c.w * 0.5f + 0.5f) * kHeight;
        if (sx < 0 || sy < 0 || sx > kWidth || sy > kHeight) continue;
        EXPECT_GE(sx, float(r.x0) - 1e-3f);
        EXPECT_LE(sx, float(r.x1) + 1e-3f);
        EXPECT_GE(sy, float(r.y0) - 1e-3f);
        EXPECT_LE(sy, float(r.y1) + 1e-3f);
      }
    }
  }
}

}  // namespace
}  // namespace hatchlight::view
