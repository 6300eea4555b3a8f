// Styles as data, switched by the `style` control: paper, ink and hatch direction follow the
// shipped styles.toml, the G-buffer is redrawn once, and nothing is drawn after.
#include <gtest/gtest.h>

#include <cmath>

#include "look_test_support.h"
#include "npr/style_file.h"

namespace hatchlight::testing {
namespace {

// Dominant orientation (radians, mod pi) of tone gradients on the disc in front of the knot
// (the bottom quarter of the frame): the structure tensor's principal direction,
// perpendicular to the strokes. (Over the knot strokes run every way.)
double stroke_normal_orientation(const InkedFrame& frame) {
  double xx = 0, yy = 0, xy = 0;
  for (int y = 0; y < kHeight / 4; ++y) {
    for (int x = 0; x + 1 < kWidth; ++x) {
      const size_t p = size_t(y) * kWidth + size_t(x);
      if (frame.visibility[p] < 0.0f || frame.visibility[p + 1] < 0.0f ||
          frame.visibility[p + kWidth] < 0.0f) {
        continue;
      }
      const double gx = frame.tone[p + 1] - frame.tone[p],
                   gy = frame.tone[p + kWidth] - frame.tone[p];
      xx += gx * gx;
      yy += gy * gy;
      xy += gx * gy;
    }
  }
  return 0.5 * std::atan2(2.0 * xy, xx - yy);
}

void expect_paper(const InkedFrame& frame, const glm::vec3& paper_srgb) {
  // The top-left corner is sky in the default exhibit.
  const size_t corner = size_t(kHeight - 1) * kWidth;
  ASSERT_LT(frame.visibility[corner], 0.0f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(frame.rgba[corner * 4 + c], paper_srgb[c] * 255.0f, 1.0f);
}

TEST(StyleSwitch, ControlSwitchesPaperInkAndHatchDirection) {
  const std::vector<npr::Style> styles = npr::load_shipped_styles();
  app::Exhibit exhibit = open_test_exhibit("default", kWidth, kHeight, {"style=ink"});
  const InkedFrame ink = read_frame(exhibit);
  expect_paper(ink, npr::find_style(styles, "ink").paper_srgb);
  EXPECT_EQ(exhibit.renderer->style().name, "ink");

  apply(exhibit, {"style=copper"});
  frame::PassesRun switched = exhibit.renderer->render(exhibit.controls);
  EXPECT_TRUE(switched.gbuffer) << "hatch angles and density live in the G-buffer";
  EXPECT_EQ(exhibit.renderer->style().name, "copper");
  frame::PassesRun idle = exhibit.renderer->render(exhibit.controls);
  EXPECT_FALSE(idle.gbuffer || idle.visibility || idle.shading);
  const InkedFrame copper = read_frame(exhibit);
  expect_paper(copper, npr::find_style(styles, "copper").paper_srgb);

  const double turn_deg =
      std::abs(glm::degrees(stroke_normal_orientation(copper) - stroke_normal_orientation(ink)));
  const double turn_mod_180 =
      std::min(std::fmod(turn_deg, 180.0), 180.0 - std::fmod(turn_deg, 180.0));
  std::printf("dominant hatch direction turned %.1f deg from ink to copper\n", turn_mod_180);
  EXPECT_GT(turn_mod_180, 15.0) << "copper's strokes run at another angle";
}

}  // namespace
}  // namespace hatchlight::testing
