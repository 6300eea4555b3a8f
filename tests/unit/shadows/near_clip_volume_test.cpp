// The near-plane clip volume decides z-pass (outside) or z-fail (may intersect).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "shadows/near_clip_volume.h"

namespace hatchlight::shadows {
namespace {

// Camera at the origin looking down -z, near plane at 0.5 m.
glm::mat4 inverse_camera() {
  glm::mat4 projection = glm::perspective(glm::radians(60.0f), 1.5f, 0.5f, 50.0f);
  glm::mat4 view = glm::lookAt(glm::vec3(0.0f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
  return glm::inverse(projection * view);
}

TEST(NearClipVolume, PointLightBehindTheCamera) {
  const NearClipVolume volume(inverse_camera(), glm::vec4(0.0f, 0.0f, 10.0f, 1.0f));
  EXPECT_TRUE(volume.may_intersect({0.0f, 0.0f, 5.0f}, 0.3f)) << "between camera and light";
  EXPECT_TRUE(volume.may_intersect({0.0f, 0.0f, -0.3f}, 0.05f)) << "between near plane and eye";
  EXPECT_FALSE(volume.may_intersect({0.0f, 0.0f, -10.0f}, 1.0f)) << "in front: z-pass is safe";
  EXPECT_FALSE(volume.may_intersect({6.0f, 0.0f, 5.0f}, 0.5f)) << "beside the pyramid";
}

TEST(NearClipVolume, PointLightInFrontOfTheCamera) {
  const NearClipVolume volume(inverse_camera(), glm::vec4(0.0f, 0.0f, -10.0f, 1.0f));
  EXPECT_TRUE(volume.may_intersect({0.0f, 0.0f, -5.0f}, 0.3f));
  EXPECT_FALSE(volume.may_intersect({0.0f, 0.0f, 3.0f}, 0.5f)) << "behind the camera";
  EXPECT_FALSE(volume.may_intersect({3.0f, 0.0f, -5.0f}, 0.5f)) << "beside the pyramid";
}

TEST(NearClipVolume, DirectionalLightSweepsTheNearRectangle) {
  // From above and behind the camera: the prism rises from the near rectangle towards +y, +z.
  const NearClipVolume volume(inverse_camera(), glm::vec4(0.0f, 1.0f, 0.5f, 0.0f));
  EXPECT_TRUE(volume.may_intersect({0.0f, 20.0f, 9.5f}, 0.2f)) << "far up the prism";
  EXPECT_FALSE(volume.may_intersect({0.0f, -3.0f, -0.5f}, 0.2f)) << "below it";
  EXPECT_FALSE(volume.may_intersect({0.0f, 5.0f, -5.0f}, 0.5f)) << "in front, clear of it";
}

}  // namespace
}  // namespace hatchlight::shadows
