// Soft visibility becomes hatch density smoothly: across a soft shadow's penumbra the ink
// darkens step by step with the visibility (a gradient of crossing strokes), not in one band.
#include <gtest/gtest.h>

#include "look_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kBins = 5;
constexpr size_t kMinBinPixels = 150;

TEST(Penumbra, InkDarkensSteadilyAcrossThePenumbra) {
  app::Exhibit exhibit =
      open_test_exhibit("analytic/sphere_over_plane", kWidth, kHeight,
                        {"technique=pcss", "light.radius=1.0", "outline.enabled=false"});
  const InkedFrame frame = read_frame(exhibit);
  const std::vector<float> target = exhibit.renderer->read_tone_target(exhibit.controls);
  double tone_sum[kBins] = {}, target_sum[kBins] = {};
  size_t pixels[kBins] = {};
  for (size_t i = 0; i < frame.tone.size(); ++i) {
    if (frame.visibility[i] < 0.0f || frame.visibility[i] >= 1.0f) continue;
    const int bin = std::min(int(frame.visibility[i] * kBins), kBins - 1);
    tone_sum[bin] += frame.tone[i];
    target_sum[bin] += target[i];
    ++pixels[bin];
  }
  double previous_tone = -1.0, previous_target = -1.0;
  for (int bin = 0; bin < kBins; ++bin) {
    ASSERT_GE(pixels[bin], kMinBinPixels)
        << "visibility bin " << bin << ": the penumbra should be wide";
    const double tone = tone_sum[bin] / double(pixels[bin]);
    const double target_tone = target_sum[bin] / double(pixels[bin]);
    std::printf("visibility [%.1f, %.1f): %5zu px, mean ink tone %.3f, target %.3f\n",
                double(bin) / kBins, double(bin + 1) / kBins, pixels[bin], tone, target_tone);
    EXPECT_GT(target_tone, previous_target + 0.02) << "bin " << bin;
    EXPECT_GT(tone, previous_tone + 0.02) << "bin " << bin;
    previous_tone = tone;
    previous_target = target_tone;
  }
}

}  // namespace
}  // namespace hatchlight::testing
