// mode=mixed end to end on llvmpipe: a synthetic "photo" of a real table and box (made by the
// reference ray caster under a known light, with a known per-channel shadow ratio ρ, texture
// and noise) is the plate; the scene's approximate geometry (the box a little too big) and
// light drive the shadow estimate; a virtual sphere stands on the table. Checked per pixel class,
// classes found on the CPU with the reference: the plate is shown where nothing virtual is;
// a virtual shadow on the table darkens the plate by the measured ρ (≈ the true one); where the
// photo already shows the box's real shadow a virtual shadow adds nothing (no double
// darkening); the sphere is inked exactly as in the ordinary mode; the real box shadows the
// virtual sphere. A frame of the wrong shape is refused.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "mr/plate_compositor.h"
#include "reference/scene_view.h"
#include "reference/visibility_image.h"
#include "render_test_support.h"
#include "scene/scene_controls.h"

namespace hatchlight {
namespace {

constexpr int kWidth = 320, kHeight = 180;
// The photo's true per-channel shadow ratio (R, G, B): a warm lamp, bluish fill light.
const glm::vec3 kTrueRho(0.42f, 0.48f, 0.58f);

std::string scene_text(float box_size_m, float sphere_z_m = 0.7f) {
  return R"(name = "tabletop"
[camera]
eye_m = [0.5, 6.0, 4.5]
target_m = [0.3, 0.3, 0.0]
fov_y_deg = 40.0
near_m = 0.5
far_m = 30.0
[light]
type = "point"
[controls]
"light.azimuth" = 270.0
"light.elevation" = 25.0
"light.distance" = 6.0
"technique" = "map"
"shadow.map_size" = 2048
[mixed]
plate = "plate-%04d.png"
frames_per_s = 200.0
[[object]]
name = "table"
mesh = "plane"
size_x_m = 7.0
size_z_m = 5.0
real = true
casts_shadow = false
[[object]]
name = "box"
mesh = "box"
size_m = [)" +
         std::to_string(box_size_m) + ", " + std::to_string(1.6f * box_size_m) + ", " +
         std::to_string(box_size_m) + R"(]
translate_m = [-1.2, )" +
         std::to_string(0.8f * box_size_m) + R"(, 0.0]
real = true
material = "cardboard"
[[object]]
name = "sphere"
mesh = "sphere"
radius_m = 0.36
translate_m = [0.25, 0.36, )" +
         std::to_string(sphere_z_m) + R"(]
)";
}

// Per pixel of the plate (rows top to bottom): the object seen, and whether the true real
// scene (table and true box only) shadows it.
struct Truth {
  cv::Mat object;       // CV_32SC1: scene object index, -1 none
  cv::Mat real_shadow;  // CV_8UC1: 255 where the photo shows a real shadow
  cv::Mat all_shadow;   // CV_8UC1: 255 where anything (real or virtual) shadows the surface
};

cv::Mat top_down(const std::vector<float>& bottom_up) {
  cv::Mat image(kHeight, kWidth, CV_32FC1);
  for (int row = 0; row < kHeight; ++row) {
    std::copy_n(bottom_up.data() + size_t(kHeight - 1 - row) * kWidth, kWidth,
                image.ptr<float>(row));
  }
  return image;
}

// The scene object index seen at each pixel (rows top to bottom), -1 for none.
cv::Mat objects_seen(const reference::SceneView& view) {
  const std::vector<reference::SurfaceHit> hits =
      reference::visible_surfaces(view.scene, view.camera);
  cv::Mat objects(kHeight, kWidth, CV_32SC1);
  for (int row = 0; row < kHeight; ++row) {
    for (int x = 0; x < kWidth; ++x)
      objects.at<int32_t>(row, x) = hits[size_t(kHeight - 1 - row) * kWidth + size_t(x)].object;
  }
  return objects;
}

Truth find_truth(const reference::SceneView& full) {
  reference::SceneView real = full;
  real.scene.objects.resize(2);  // table, box: the photo's world
  Truth truth;
  truth.object = objects_seen(full);
  const reference::LightSampling hard{reference::LightMode::Hard, 1};
  const cv::Mat real_visibility =
      top_down(reference::render_visibility(real.scene, real.camera, real.light, hard));
  const cv::Mat all_visibility =
      top_down(reference::render_visibility(full.scene, full.camera, full.light, hard));
  truth.real_shadow = (real_visibility >= 0.0f) & (real_visibility < 0.5f);
  truth.all_shadow = (all_visibility >= 0.0f) & (all_visibility < 0.5f);
  return truth;
}

// The photo: table and box albedo with a faint texture, the real shadow at kTrueRho, the
// background grey, sensor noise. The virtual sphere is not in it.
cv::Mat make_photo(const Truth& truth, const cv::Mat& photo_objects, unsigned seed) {
  std::mt19937 random(seed);
  std::normal_distribution<float> noise(0.0f, 2.0f);
  cv::Mat bgr(kHeight, kWidth, CV_8UC3);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int object = photo_objects.at<int32_t>(y, x);
      glm::vec3 rgb = object == 0   ? glm::vec3(205, 185, 150)
                      : object == 1 ? glm::vec3(150, 120, 95)
                                    : glm::vec3(70, 75, 80);
      rgb *= 1.0f + 0.04f * std::sin(0.7f * float(x)) * std::sin(0.5f * float(y));  // wood grain
      if (truth.real_shadow.at<uint8_t>(y, x) != 0) rgb *= kTrueRho;
      for (int c = 0; c < 3; ++c) {
        bgr.at<cv::Vec3b>(y, x)[2 - c] = cv::saturate_cast<uint8_t>(rgb[c] + noise(random));
      }
    }
  }
  return bgr;
}

cv::Mat output_top_down(const frame::Renderer& renderer) {
  const std::vector<uint8_t> rgba = renderer.read_output_rgba();
  cv::Mat rgb(kHeight, kWidth, CV_8UC3);
  for (int row = 0; row < kHeight; ++row) {
    for (int x = 0; x < kWidth; ++x) {
      const uint8_t* p = &rgba[(size_t(kHeight - 1 - row) * kWidth + size_t(x)) * 4];
      rgb.at<cv::Vec3b>(row, x) = {p[0], p[1], p[2]};
    }
  }
  return rgb;
}

class MixedRealityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        std::filesystem::temp_directory_path() / ("hatchlight-mixed-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    // The photo is of the true box (0.8 m); the scene's approximation is 6 % bigger.
    write(dir_ / "true.toml", scene_text(0.8f));
    write(dir_ / "scene.toml", scene_text(0.85f));
    reference::SceneView full =
        reference::open_scene_view({(dir_ / "true.toml").string(), {}, kWidth, kHeight});
    truth_ = find_truth(full);
    reference::SceneView real = full;
    real.scene.objects.resize(2);
    const cv::Mat photo_objects = objects_seen(real);
    for (int i = 0; i < 2; ++i) {
      photos_.push_back(make_photo(truth_, photo_objects, unsigned(i + 1)));
      char name[32];
      std::snprintf(name, sizeof name, "plate-%04d.png", i);
      ASSERT_TRUE(cv::imwrite((dir_ / name).string(), photos_.back()));
    }
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  static void write(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path) << text;
  }

  std::filesystem::path dir_;
  Truth truth_;
  std::vector<cv::Mat> photos_;
};

// Median over `mask` of output / plate, per channel (R, G, B).
glm::vec3 median_ratio(const cv::Mat& output_rgb, const cv::Mat& photo_bgr, const cv::Mat& mask) {
  std::vector<float> ratios[3];
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      if (mask.at<uint8_t>(y, x) == 0) continue;
      for (int c = 0; c < 3; ++c) {
        const float plate = std::max(1.0f, float(photo_bgr.at<cv::Vec3b>(y, x)[2 - c]));
        ratios[c].push_back(float(output_rgb.at<cv::Vec3b>(y, x)[c]) / plate);
      }
    }
  }
  glm::vec3 median(0.0f);
  for (int c = 0; c < 3; ++c) {
    std::nth_element(ratios[c].begin(), ratios[c].begin() + long(ratios[c].size() / 2),
                     ratios[c].end());
    median[c] = ratios[c][ratios[c].size() / 2];
  }
  return median;
}

cv::Mat interior(const cv::Mat& mask) {
  cv::Mat eroded;
  cv::erode(mask, eroded, cv::getStructuringElement(cv::MORPH_RECT, {9, 9}));
  return eroded;
}

TEST_F(MixedRealityTest, CompositesVirtualShadowsOverThePlateWithoutDarkeningRealShadowsTwice) {
  app::Exhibit exhibit =
      testing::open_test_exhibit((dir_ / "scene.toml").string(), kWidth, kHeight, {"mode=mixed"});
  frame::Renderer& renderer = *exhibit.renderer;
  mr::PlateCompositor compositor(renderer.scene(), float(kWidth) / float(kHeight));
  const reference::ReferenceLight light =
      reference::reference_light(renderer.scene(), exhibit.controls);
  const scene::Plate plate = compositor.composite(photos_[0], light);
  renderer.set_plate(plate);
  renderer.render(exhibit.controls);
  const cv::Mat mixed = output_top_down(renderer);
  ASSERT_EQ(glGetError(), GLenum(GL_NO_ERROR));

  const cv::Mat table = truth_.object == 0, box = truth_.object == 1, sphere = truth_.object == 2;
  const cv::Mat nothing = truth_.object == -1;
  const cv::Mat virtual_shadow_only = interior(table & truth_.all_shadow & ~truth_.real_shadow);
  const cv::Mat both_shadows = interior(table & truth_.all_shadow & truth_.real_shadow);
  const cv::Mat lit_table = interior(table & ~truth_.all_shadow);
  // The scene must make each class, or the checks below prove nothing.
  ASSERT_GT(cv::countNonZero(virtual_shadow_only), 150);
  ASSERT_GT(cv::countNonZero(lit_table), 1000);
  ASSERT_GT(cv::countNonZero(interior(sphere)), 100);

  const glm::vec3 lit = median_ratio(mixed, photos_[0], lit_table);
  const glm::vec3 background = median_ratio(mixed, photos_[0], interior(nothing | box));
  const glm::vec3 darkened = median_ratio(mixed, photos_[0], virtual_shadow_only);
  std::printf(
      "plate / output medians: lit %.3f %.3f %.3f, background %.3f, virtual shadow %.3f %.3f %.3f "
      "(true rho %.2f %.2f %.2f; measured on the table %.3f %.3f %.3f)\n",
      lit.r, lit.g, lit.b, background.g, darkened.r, darkened.g, darkened.b, kTrueRho.r, kTrueRho.g,
      kTrueRho.b, plate.rho_rgb[1].r, plate.rho_rgb[1].g, plate.rho_rgb[1].b);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(lit[c], 1.0f, 0.02f) << "channel " << c;
    EXPECT_NEAR(background[c], 1.0f, 0.02f) << "channel " << c;
    EXPECT_NEAR(darkened[c], kTrueRho[c], 0.05f) << "channel " << c;
  }
  if (cv::countNonZero(both_shadows) > 0) {
    const glm::vec3 doubled = median_ratio(mixed, photos_[0], both_shadows);
    std::printf("real and virtual shadow: %.3f %.3f %.3f (%d px)\n", doubled.r, doubled.g,
                doubled.b, cv::countNonZero(both_shadows));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(doubled[c], 1.0f, 0.03f) << "channel " << c;
  }
  ASSERT_GT(cv::countNonZero(both_shadows), 50)
      << "the sphere's shadow must overlap the box's somewhere";

  // The virtual sphere is inked exactly as in the ordinary mode.
  scene::apply_tokens(exhibit.controls, {"mode=normal"}, "test");
  renderer.invalidate(frame::StalePasses::all());
  renderer.render(exhibit.controls);
  const cv::Mat normal = output_top_down(renderer);
  cv::Mat difference, channels[3];
  cv::absdiff(normal, mixed, difference);
  cv::split(difference, channels);
  const cv::Mat differs = cv::max(cv::max(channels[0], channels[1]), channels[2]) > 0;
  EXPECT_EQ(cv::countNonZero(differs & interior(sphere)), 0)
      << "the sphere's ink changed with the mode";
  EXPECT_GT(cv::countNonZero(differs & table), kWidth * kHeight / 10)
      << "the table must show the plate in mixed mode, paper and ink otherwise";
}

TEST_F(MixedRealityTest, TheRealBoxShadowsTheVirtualSphere) {
  // The sphere moved back into the box's shadow.
  write(dir_ / "behind_box.toml", scene_text(0.8f, 0.4f));
  app::Exhibit exhibit = testing::open_test_exhibit((dir_ / "behind_box.toml").string(), kWidth,
                                                    kHeight, {"mode=mixed"});
  frame::Renderer& renderer = *exhibit.renderer;
  renderer.render(exhibit.controls);
  const std::vector<float> visibility = renderer.read_visibility();
  const cv::Mat shown = top_down(visibility) < 0.5f;
  // Where the reference says the box alone shadows the sphere, the renderer agrees on nearly
  // every pixel.
  reference::SceneView box_only =
      reference::open_scene_view({(dir_ / "behind_box.toml").string(), {}, kWidth, kHeight});
  box_only.scene.objects[2].casts_shadow = false;
  const Truth truth = find_truth(box_only);
  const cv::Mat sphere = interior(truth.object == 2);
  const cv::Mat box_shadow_on_sphere = sphere & truth.all_shadow;
  const int expected = cv::countNonZero(box_shadow_on_sphere);
  ASSERT_GT(expected, 20);
  const int agreed = cv::countNonZero(box_shadow_on_sphere & shown);
  std::printf("sphere pixels shadowed: %d by the reference, %d of them by the renderer\n", expected,
              agreed);
  EXPECT_GE(agreed, expected * 9 / 10);
}

TEST_F(MixedRealityTest, RefusesAFrameOfAnotherShape) {
  reference::SceneView view =
      reference::open_scene_view({(dir_ / "scene.toml").string(), {}, kWidth, kHeight});
  mr::PlateCompositor compositor(view.scene, float(kWidth) / float(kHeight));
  const cv::Mat square(200, 200, CV_8UC3, cv::Scalar(128, 128, 128));
  EXPECT_THROW(compositor.composite(square, view.light), std::invalid_argument);
  EXPECT_THROW(compositor.composite(cv::Mat(kHeight, kWidth, CV_8UC1), view.light),
               std::invalid_argument);
}

}  // namespace
}  // namespace hatchlight
