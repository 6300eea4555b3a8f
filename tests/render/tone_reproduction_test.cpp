// The headline number of the look: on the default exhibit at 1280x720 the ink, blurred by a
// Gaussian of a few stroke spacings, reproduces the tone the shading asked for (the
// renderer's own tone target, `render --aux tone`) within RMSE 0.05 and |bias| 0.03 in
// every 10 % tone bin. The figures are printed.
#include <gtest/gtest.h>

#include <cstdio>

#include "npr/tonal_art_map.h"
#include "npr/tone_reproduction.h"
#include "render_test_support.h"

namespace hatchlight::testing {
namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
// Bins with fewer pixels than this are printed but not held to the bounds: a few hundred
// pixels are a handful of strokes, too few for a mean.
constexpr std::size_t kMinBinPixels = 2000;
// The eye integrates hatching over a few strokes; "2-3 stroke spacings" (issue 3).
constexpr double kSigmaStrokeSpacings = 2.5;

TEST(ToneReproduction, DefaultExhibitInkMatchesTheTargetToneInEveryBin) {
  app::Exhibit exhibit = open_test_exhibit("default", kWidth, kHeight, {"outline.enabled=false"});
  frame::Renderer& renderer = *exhibit.renderer;
  renderer.render(exhibit.controls);
  const std::vector<float> target = renderer.read_tone_target(exhibit.controls);
  const std::vector<float> rendered = npr::tone_of_rgba(
      renderer.read_output_rgba(), renderer.style().ink_srgb, renderer.style().paper_srgb);

  // The stroke spacing of the middle tone at the finest level, in texels; the G-buffer picks
  // the level at which a texel is about a pixel across.
  const npr::TonalArtMap map = npr::generate_tonal_art_map(npr::TonalArtMapParams{});
  const double spacing_px = map.mean_stroke_spacing_texels[std::size_t(map.tone_count() / 2)];
  const double sigma_px = kSigmaStrokeSpacings * spacing_px;
  const npr::ToneReport report = npr::compare_tone(rendered, target, kWidth, kHeight, sigma_px);

  std::printf(
      "tone reproduction, default exhibit %dx%d, Gaussian sigma %.1f px (%.1f x %.1f px "
      "spacing):\n",
      kWidth, kHeight, sigma_px, kSigmaStrokeSpacings, spacing_px);
  std::printf("  all: %zu px, RMSE %.4f, bias %+.4f\n", report.pixels, report.rmse, report.bias);
  std::size_t bins_held = 0;
  for (const npr::ToneBin& bin : report.bins) {
    std::printf("  tone [%.1f, %.1f): %8zu px, RMSE %.4f, bias %+.4f\n", bin.target_from,
                bin.target_to, bin.pixels, bin.rmse, bin.bias);
    if (bin.pixels < kMinBinPixels) continue;
    ++bins_held;
    EXPECT_LE(bin.rmse, 0.05) << "tone bin from " << bin.target_from;
    EXPECT_LE(std::abs(bin.bias), 0.03) << "tone bin from " << bin.target_from;
  }
  EXPECT_GE(bins_held, 5u) << "the exhibit should span most of the tone range";
  EXPECT_LE(report.rmse, 0.05);
  EXPECT_LE(std::abs(report.bias), 0.03);
}

}  // namespace
}  // namespace hatchlight::testing
