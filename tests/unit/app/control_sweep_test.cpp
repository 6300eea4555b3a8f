// render --sweep: the whole range is checked before the first frame, and each frame's value
// lies between the ends.
#include "kiosk/control_sweep.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace hatchlight::app {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_control_sweep(text);
  } catch (const std::runtime_error& error) {
    return error.what();
  }
  return "(accepted)";
}

TEST(ControlSweep, MovesLinearlyOverTheFrames) {
  const ControlSweep sweep = parse_control_sweep("light.elevation=0:90");
  EXPECT_EQ(swept_assignment(sweep, 0, 3), "light.elevation=0");
  EXPECT_EQ(swept_assignment(sweep, 1, 3), "light.elevation=30");
  EXPECT_EQ(swept_assignment(sweep, 2, 3), "light.elevation=60");
  const ControlSweep down = parse_control_sweep("light.elevation=90:-90");
  EXPECT_EQ(swept_assignment(down, 1, 2), "light.elevation=0");
}

TEST(ControlSweep, AWrappingKeyTakesAnyFiniteEndsAndWraps) {
  const ControlSweep sweep = parse_control_sweep("light.azimuth=270:450");
  EXPECT_EQ(swept_assignment(sweep, 1, 2), "light.azimuth=0");
  EXPECT_EQ(swept_assignment(sweep, 0, 2), "light.azimuth=270");
}

TEST(ControlSweep, AnEndOutsideTheKeysRangeIsRefusedBeforeAnyFrame) {
  // Frame 1 of 3 would have been 333.33: now refused before frame 0 is drawn.
  const std::string to = error_of("light.elevation=0:1000");
  EXPECT_EQ(to.rfind("--sweep light.elevation=0:1000: TO: ", 0), 0u) << to;
  EXPECT_NE(to.find("90"), std::string::npos) << to;  // names the range
  EXPECT_EQ(error_of("light.distance=0.1:5").rfind("--sweep light.distance=0.1:5: FROM: ", 0), 0u);
}

TEST(ControlSweep, EndsMustBeWholeNumbers) {
  EXPECT_EQ(error_of("light.azimuth=0:360:5abc"),
            "--sweep light.azimuth=0:360:5abc: TO: expected a number, got '360:5abc'");
  EXPECT_EQ(error_of("light.azimuth=0:5abc"),
            "--sweep light.azimuth=0:5abc: TO: expected a number, got '5abc'");
  EXPECT_EQ(error_of("light.azimuth=:90"),
            "--sweep light.azimuth=:90: FROM: expected a number, got ''");
  EXPECT_EQ(error_of("light.azimuth=0:inf"),
            "--sweep light.azimuth=0:inf: TO: expected a number, got 'inf'");
}

TEST(ControlSweep, TheKeyMustBeAFloatControl) {
  EXPECT_EQ(error_of("light.azimuth"), "--sweep light.azimuth: expected KEY=FROM:TO");
  EXPECT_EQ(error_of("technique=0:1"), "--sweep technique=0:1: technique: not a float control key");
  EXPECT_EQ(error_of("light.nope=0:1"),
            "--sweep light.nope=0:1: light.nope: not a float control key");
}

}  // namespace
}  // namespace hatchlight::app
