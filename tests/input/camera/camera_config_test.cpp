// The [camera] table: defaults, every field read, and errors naming file, line and key.
#include <gtest/gtest.h>

#include <string>

#include "camera/camera_config.h"

namespace hatchlight::camera {
namespace {

TEST(CameraConfig, AbsentTableMeansNoCamera) {
  auto config = parse_camera_config("[input.knob0]\nkey = \"light.azimuth\"\n", "inputd.toml");
  ASSERT_TRUE(config) << config.error().describe();
  EXPECT_FALSE(config.value().enabled);
}

TEST(CameraConfig, ReadsEveryField) {
  const std::string text = R"([camera]
enabled = true
source = "synthetic"
width = 320
height = 240
frames_per_s = 25
intrinsics = { fx = 300.0, fy = 310, cx = 160.5, cy = 120 }
pose = { yaw = 180.0, pitch = 30.0, roll = -2.5 }
azimuth_input = "torch.az"
elevation_input = "torch.el"
loss_timeout_ms = 500
synthetic_gap_s = [1.0, 2.5]
[camera.tracker]
absolute_threshold = 190
relative_threshold = 0.8
min_area_px = 20
max_area_px = 3000
smoothing_time_constant_ms = 50
frames_to_switch_on = 3
frames_to_switch_off = 6
)";
  auto read = parse_camera_config(text, "inputd.toml");
  ASSERT_TRUE(read) << read.error().describe();
  const CameraConfig& config = read.value();
  EXPECT_TRUE(config.enabled);
  EXPECT_EQ(config.source, CameraConfig::Source::Synthetic);
  EXPECT_EQ(config.width_px, 320);
  EXPECT_DOUBLE_EQ(*config.frames_per_s, 25.0);
  EXPECT_DOUBLE_EQ(config.intrinsics.fy_px, 310.0);
  EXPECT_DOUBLE_EQ(config.intrinsics.cx_px, 160.5);
  EXPECT_DOUBLE_EQ(config.pose.roll_deg, -2.5);
  EXPECT_EQ(config.azimuth_input, "torch.az");
  EXPECT_EQ(config.loss_timeout_ms, 500);
  EXPECT_DOUBLE_EQ(*config.synthetic_gap_to_s, 2.5);
  EXPECT_EQ(config.tracker.absolute_threshold, 190);
  EXPECT_EQ(config.tracker.frames_to_switch_off, 6);
}

TEST(CameraConfig, DefaultIntrinsicsFollowTheFrameSize) {
  auto read = parse_camera_config("[camera]\nwidth = 320\nheight = 200\n", "f.toml");
  ASSERT_TRUE(read) << read.error().describe();
  EXPECT_DOUBLE_EQ(read.value().intrinsics.cx_px, 160.0);
  EXPECT_DOUBLE_EQ(read.value().intrinsics.cy_px, 100.0);
}

struct BadCase {
  const char* text;
  const char* expected;  // the start of describe()
};

class CameraConfigRejects : public testing::TestWithParam<BadCase> {};

TEST_P(CameraConfigRejects, NamingLineAndField) {
  auto read = parse_camera_config(GetParam().text, "inputd.toml");
  ASSERT_FALSE(read) << "accepted: " << GetParam().text;
  EXPECT_EQ(read.error().describe().rfind(GetParam().expected, 0), 0u) << read.error().describe();
}

INSTANTIATE_TEST_SUITE_P(
    Fields, CameraConfigRejects,
    testing::Values(BadCase{"[camera]\nsource = \"webcam\"\n",
                            "inputd.toml:2: camera.source: 'webcam' is not one of"},
                    BadCase{"[camera]\nsource = \"file\"\n", "inputd.toml:1: camera.path: missing"},
                    BadCase{"[camera]\nenabled = 1\n",
                            "inputd.toml:2: camera.enabled: must be true or false"},
                    BadCase{"[camera]\nwidth = 0\n",
                            "inputd.toml:2: camera.width: must be an integer in 16..4096"},
                    BadCase{"[camera]\n\nframes_per_s = 0\n",
                            "inputd.toml:3: camera.frames_per_s: must be a number in (0"},
                    BadCase{"[camera]\nintrinsics = { fx = -1.0 }\n",
                            "inputd.toml:2: camera.intrinsics.fx: must be a number"},
                    BadCase{"[camera]\nintrinsics = { f = 1.0 }\n",
                            "inputd.toml:2: camera.intrinsics.f: unknown field"},
                    BadCase{"[camera]\npose = { pitch = 90.0 }\n",
                            "inputd.toml:2: camera.pose.pitch: must be a number in [-89, 89]"},
                    BadCase{"[camera]\npose = 3\n", "inputd.toml:2: camera.pose: expected a table"},
                    BadCase{"[camera]\nzoom = 2\n", "inputd.toml:2: camera.zoom: unknown field"},
                    BadCase{"[camera]\nsynthetic_gap_s = [3.0, 1.0]\n",
                            "inputd.toml:2: camera.synthetic_gap_s: the end must come after"},
                    BadCase{"[camera]\nazimuth_input = \"a\"\nelevation_input = \"a\"\n",
                            "inputd.toml:3: camera.elevation_input: must differ"},
                    BadCase{"[camera.tracker]\nmin_area_px = 50\nmax_area_px = 10\n",
                            "inputd.toml:3: camera.tracker.max_area_px: must be at least"},
                    BadCase{"[camera.tracker]\nrelative_threshold = nan\n",
                            "inputd.toml:2: camera.tracker.relative_threshold: must be a number"},
                    BadCase{"camera = 5\n", "inputd.toml:1: camera: expected a table"}));

TEST(CameraConfig, MissingFileIsNamed) {
  auto read = load_camera_config("/nonexistent/inputd.toml");
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().describe(), "/nonexistent/inputd.toml: No such file or directory");
}

}  // namespace
}  // namespace hatchlight::camera

namespace hatchlight::camera {
namespace {

TEST(ShippedCameraConfig, IsDisabledAndReadable) {
  auto read = load_camera_config(HATCHLIGHT_SOURCE_DIR "/config/inputd.toml");
  ASSERT_TRUE(read) << read.error().describe();
  EXPECT_FALSE(read.value().enabled) << "the shipped config must not need a camera";
  EXPECT_EQ(read.value().source, CameraConfig::Source::Libcamera);
  auto e2e = load_camera_config(HATCHLIGHT_SOURCE_DIR "/tests/e2e/camera.toml");
  ASSERT_TRUE(e2e) << e2e.error().describe();
  EXPECT_EQ(e2e.value().source, CameraConfig::Source::Synthetic);
}

}  // namespace
}  // namespace hatchlight::camera
