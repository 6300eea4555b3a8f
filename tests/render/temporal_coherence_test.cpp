// Temporal coherence: strokes live in the surfaces' hatch coordinates and the tonal art map's
// strokes are nested across tones, so a light moving slowly adds or removes a few strokes
// where the tone changes and moves none. Bounded: the fraction of surface pixels whose ink
// flips (inked <-> paper) between frames.
#include <gtest/gtest.h>

#include <algorithm>

#include "look_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kFrames = 6;
constexpr double kAzimuthStepDeg = 0.5;  // a visitor turning the knob slowly
constexpr float kInkedTone = 0.5f;

TEST(TemporalCoherence, ASlowlyMovingLightFlipsFewPixels) {
  app::Exhibit exhibit = open_test_exhibit("default", kWidth, kHeight, {"light.azimuth=35"});
  InkedFrame previous = read_frame(exhibit);
  double worst = 0.0, sum = 0.0;
  for (int frame = 1; frame < kFrames; ++frame) {
    apply(exhibit, {"light.azimuth=" + std::to_string(35.0 + kAzimuthStepDeg * frame)});
    InkedFrame current = read_frame(exhibit);
    size_t surface = 0, flipped = 0;
    for (size_t i = 0; i < current.tone.size(); ++i) {
      if (current.visibility[i] < 0.0f) continue;
      ++surface;
      flipped += (current.tone[i] < kInkedTone) != (previous.tone[i] < kInkedTone);
    }
    const double fraction = double(flipped) / double(surface);
    worst = std::max(worst, fraction);
    sum += fraction;
    previous = std::move(current);
  }
  std::printf(
      "light moving %.1f deg a frame: %.2f %% of surface pixels flip per frame on average, %.2f %% "
      "at most\n",
      kAzimuthStepDeg, 100.0 * sum / (kFrames - 1), 100.0 * worst);
  EXPECT_LT(worst, 0.03);
}

}  // namespace
}  // namespace hatchlight::testing
