// Golden images of the look (tests/render/golden/*.png, 320x180), compared as tone with a
// tolerance: the ink read back as tone and blurred a little (sigma 2 px, below a stroke
// spacing, so strokes still count), against the golden's, RMSE <= 0.03 and |bias| <= 0.01.
// Exact equality is unfit: another llvmpipe or GPU rounds coverage and edges differently.
// The goldens are `hatchlight render --scene S [--set style=copper] --width 320 --height 180`
// frames; when the look changes on purpose, render them again and say why in the commit.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "look_test_support.h"
#include "npr/tone_reproduction.h"
#include "npr/style_file.h"

namespace hatchlight::testing {
namespace {

constexpr double kSigmaPx = 2.0;

// The golden as tone in `style`'s ink and paper, rows bottom to top like GL read-backs.
std::vector<float> golden_tone(const std::string& name, const npr::Style& style) {
  const cv::Mat bgr = cv::imread(
      std::string(HATCHLIGHT_SOURCE_DIR) + "/tests/render/golden/" + name, cv::IMREAD_COLOR);
  EXPECT_EQ(bgr.cols, kWidth);
  EXPECT_EQ(bgr.rows, kHeight);
  std::vector<uint8_t> rgba(size_t(kWidth) * kHeight * 4, 255);
  for (int y = 0; y < bgr.rows; ++y) {
    for (int x = 0; x < bgr.cols; ++x) {
      const cv::Vec3b pixel = bgr.at<cv::Vec3b>(bgr.rows - 1 - y, x);
      for (int c = 0; c < 3; ++c)
        rgba[(size_t(y) * kWidth + size_t(x)) * 4 + size_t(c)] = pixel[2 - c];
    }
  }
  return npr::tone_of_rgba(rgba, style.ink_srgb, style.paper_srgb);
}

npr::ToneReport against_golden(const std::string& scene, const std::string& style_name,
                               const std::string& golden) {
  app::Exhibit exhibit = open_test_exhibit(scene, kWidth, kHeight, {"style=" + style_name});
  const InkedFrame frame = read_frame(exhibit);
  const std::vector<float> expected = golden_tone(golden, exhibit.renderer->style());
  return npr::compare_tone(frame.tone, expected, kWidth, kHeight, kSigmaPx);
}

void expect_matches(const std::string& scene, const std::string& style, const std::string& golden) {
  const npr::ToneReport report = against_golden(scene, style, golden);
  std::printf("%s (%s) against %s: tone RMSE %.4f, bias %+.4f\n", scene.c_str(), style.c_str(),
              golden.c_str(), report.rmse, report.bias);
  EXPECT_LE(report.rmse, 0.03) << golden;
  EXPECT_LE(std::abs(report.bias), 0.01) << golden;
}

TEST(GoldenLook, InkStyle) { expect_matches("default", "ink", "default_ink_320x180.png"); }
TEST(GoldenLook, CopperStyle) { expect_matches("default", "copper", "default_copper_320x180.png"); }
TEST(GoldenLook, Gallery) { expect_matches("look_gallery", "ink", "look_gallery_320x180.png"); }

// The comparison can tell the styles apart: copper's strokes against ink's golden miss.
TEST(GoldenLook, AnotherStyleDoesNotMatch) {
  const npr::ToneReport report = against_golden("default", "copper", "default_ink_320x180.png");
  std::printf("copper against the ink golden: tone RMSE %.4f\n", report.rmse);
  EXPECT_GT(report.rmse, 0.06);
}

}  // namespace
}  // namespace hatchlight::testing
