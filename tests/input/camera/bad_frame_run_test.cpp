#include "camera/bad_frame_run.h"

#include <gtest/gtest.h>

namespace hatchlight::camera {
namespace {

TEST(BadFrameRun, SaysARunOnceAndItsLengthWhenAGoodFrameEndsIt) {
  BadFrameRun run;
  EXPECT_EQ(run.good(), std::nullopt) << "good frames with no run before them end nothing";
  EXPECT_TRUE(run.dropped());
  EXPECT_FALSE(run.dropped());
  EXPECT_FALSE(run.dropped());
  EXPECT_EQ(run.good(), 3);
  EXPECT_EQ(run.good(), std::nullopt);
  EXPECT_TRUE(run.dropped()) << "a new run is said again";
  EXPECT_EQ(run.good(), 1);
}

}  // namespace
}  // namespace hatchlight::camera
