// The camera as a daemon input: synthetic frames → tracker → Position events → the mapping's
// light.azimuth/elevation, close to the truth; bad frames dropped; a stalled feed reported
// once as absent, the light kept, and followed again when frames return.
#include <gtest/gtest.h>

#include <cstdlib>
#include <deque>

#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include "camera/camera_config.h"
#include "camera/open_frame_source.h"
#include "camera/synthetic_scene.h"
#include "control/util/unique_fd.h"
#include "inputd/camera_input.h"
#include "mapping/mapping.h"

namespace hatchlight::inputd {
namespace {

// A source the test feeds by hand: its eventfd is readable while frames are queued.
class ScriptedSource : public camera::FrameSource {
 public:
  explicit ScriptedSource(std::deque<camera::FrameRead>& queue)
      : queue_(queue), fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}
  int fd() const override { return fd_.get(); }
  camera::FrameRead read() override {
    if (queue_.empty()) return {};
    camera::FrameRead next = std::move(queue_.front());
    queue_.pop_front();
    return next;
  }
  const std::string& description() const override { return name_; }

 private:
  std::deque<camera::FrameRead>& queue_;
  control::UniqueFd fd_;
  std::string name_ = "scripted";
};

constexpr const char* kMapping = R"(
[input.flashlight_azimuth]
key = "light.azimuth"
action = "absolute"
input_range = [0, 360000]
range = [0.0, 359.999]

[input.flashlight_elevation]
key = "light.elevation"
action = "absolute"
input_range = [-90000, 90000]
range = [-90.0, 90.0]
)";

double value_of(const control::Update& state, const std::string& key) {
  for (const control::Assignment& a : state) {
    if (a.key == key) return std::get<double>(a.value);
  }
  ADD_FAILURE() << key << " not in state";
  return 0.0;
}

class CameraInputTest : public testing::Test {
 protected:
  void SetUp() override {
    config_.enabled = true;
    config_.intrinsics = {500.0, 500.0, 320.0, 240.0};
    config_.pose = {.yaw_deg = 180.0, .pitch_deg = 35.0, .roll_deg = 0.0};
    config_.loss_timeout_ms = 500;
    auto mapping = mapping::Mapping::parse(kMapping, "test.toml");
    ASSERT_TRUE(mapping) << mapping.error().describe();
    mapping_.emplace(std::move(mapping).value());
    log_ = std::make_shared<spdlog::sinks::ostream_sink_mt>(log_text_);
    previous_ = spdlog::default_logger();
    spdlog::set_default_logger(std::make_shared<spdlog::logger>("test", log_));
  }
  void TearDown() override { spdlog::set_default_logger(previous_); }

  std::unique_ptr<CameraInput> make_input(std::int64_t now_ns) {
    return std::make_unique<CameraInput>(
        config_, [this] { return std::make_unique<ScriptedSource>(queue_); }, now_ns);
  }

  // Queues `frame` and serves the input as the daemon would after poll() said readable.
  void feed(CameraInput& input, cv::Mat frame, std::int64_t t_ns) {
    camera::FrameRead read;
    read.status = camera::FrameRead::Status::Frame;
    read.frame = {std::move(frame), t_ns};
    queue_.push_back(std::move(read));
    std::vector<pollfd> fds;
    input.append_poll_fds(fds);
    ASSERT_EQ(fds.size(), 1u);
    fds[0].revents = POLLIN;
    for (const mapping::TimedInput& event : input.service(fds, t_ns)) mapping_->apply(event.event);
  }
  void idle(CameraInput& input, std::int64_t now_ns) {
    std::vector<pollfd> fds;
    input.append_poll_fds(fds);
    for (const mapping::TimedInput& event : input.service(fds, now_ns))
      mapping_->apply(event.event);
  }
  std::string log() {
    spdlog::default_logger()->flush();
    return log_text_.str();
  }
  static int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
      ++n;
    return n;
  }

  camera::CameraConfig config_;
  std::optional<mapping::Mapping> mapping_;
  std::deque<camera::FrameRead> queue_;
  std::ostringstream log_text_;
  std::shared_ptr<spdlog::sinks::ostream_sink_mt> log_;
  std::shared_ptr<spdlog::logger> previous_;
};

constexpr std::int64_t kFrameNs = 33'333'333;

TEST_F(CameraInputTest, TrackedFlashlightDrivesTheMappedLight) {
  camera::SyntheticSceneConfig scene_config;
  scene_config.off_every_s = 0.0;
  const camera::SyntheticScene scene(scene_config);
  const camera::CameraGeometry geometry(config_.intrinsics, config_.pose);
  auto input = make_input(0);
  double worst_deg = 0.0;
  for (int i = 0; i < 120; ++i) {
    camera::SyntheticFrame frame = scene.render(i);
    feed(*input, frame.bgr, (i + 1) * kFrameNs);
    if (i < 10 || frame.truth.dropped || frame.truth.burst) continue;
    const control::Update state = mapping_->full_state();
    const camera::LightDirection sent{value_of(state, "light.azimuth"),
                                      value_of(state, "light.elevation")};
    worst_deg = std::max(
        worst_deg, camera::angle_between_deg(sent, geometry.direction_of(frame.truth.flashlight)));
  }
  std::printf("camera → mapping → light: worst angular error %.3f° over 110 frames\n", worst_deg);
  // Smoothing lag (≈ 0.5°) plus holding through a 2-frame burst (≈ 1.1°).
  EXPECT_LT(worst_deg, 2.0);
  EXPECT_EQ(input->devices(), (std::vector<control::DevicePresence>{{"camera.flashlight", true}}));
}

TEST_F(CameraInputTest, BadFramesAreDroppedAndSaidOnce) {
  auto input = make_input(0);
  for (int i = 0; i < 5; ++i) feed(*input, cv::Mat(), (i + 1) * kFrameNs);
  feed(*input, cv::Mat(10, 10, CV_8UC1), 6 * kFrameNs);
  EXPECT_EQ(count(log(), "frame dropped"), 1) << log();
  EXPECT_NE(log().find("empty frame"), std::string::npos) << log();
  feed(*input, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(30)), 7 * kFrameNs);
  EXPECT_NE(log().find("good frames again after 6 bad"), std::string::npos) << log();
}

TEST_F(CameraInputTest, StalledFeedKeepsTheLightReportsOnceAndRecovers) {
  camera::SyntheticSceneConfig scene_config;
  scene_config.off_every_s = 0.0;
  scene_config.dropout_every_frames = 0;
  scene_config.burst_every_frames = 0;
  const camera::SyntheticScene scene(scene_config);
  auto input = make_input(0);
  std::int64_t t = 0;
  int i = 0;
  for (; i < 30; ++i) feed(*input, scene.render(i).bgr, t += kFrameNs);
  const control::Update before = mapping_->full_state();
  // No frames for 2 s: lost once (not once per check), absent, the light unchanged.
  for (int step = 0; step < 40; ++step) idle(*input, t += 50'000'000);
  EXPECT_EQ(count(log(), "no frame for 500 ms"), 1) << log();
  EXPECT_EQ(input->devices(),
            (std::vector<control::DevicePresence>{
                {"camera.flashlight", false, "no frame for 500 ms from scripted"}}));
  EXPECT_EQ(mapping_->full_state(), before);
  // While lost, the next wake-up is the reopen, 5 s after the loss (not every frame time).
  ASSERT_TRUE(input->next_deadline_ns());
  EXPECT_GT(*input->next_deadline_ns(), t);
  // Frames return (the flashlight has moved on): present again, and the light follows.
  i += 60;
  for (int k = 0; k < 5; ++k, ++i) feed(*input, scene.render(i).bgr, t += kFrameNs);
  EXPECT_EQ(count(log(), "frames again"), 1) << log();
  EXPECT_EQ(input->devices(), (std::vector<control::DevicePresence>{{"camera.flashlight", true}}));
  EXPECT_NE(mapping_->full_state(), before);
}

TEST_F(CameraInputTest, SlowOpenIsNotALoss) {
  // Opened at 0, but the daemon first serves it at 0.8 s (opening took that long under load):
  // the first frame is due 0.5 s after that, not 0.5 s after 0.
  auto input = make_input(0);
  idle(*input, 800'000'000);
  idle(*input, 1'200'000'000);
  EXPECT_EQ(count(log(), "no frame for"), 0) << log();
  EXPECT_EQ(input->devices(), (std::vector<control::DevicePresence>{{"camera.flashlight", true}}));
  idle(*input, 1'300'000'000);
  EXPECT_EQ(count(log(), "no frame for"), 1) << log();
}

TEST_F(CameraInputTest, FeedLostForLongIsReopened) {
  int opened = 0;
  CameraInput input(
      config_,
      [&] {
        ++opened;
        return std::make_unique<ScriptedSource>(queue_);
      },
      0);
  ASSERT_EQ(opened, 1);
  std::int64_t t = 0;
  for (int step = 0; step < 100; ++step) idle(input, t += 50'000'000);  // 5 s without a frame
  EXPECT_EQ(opened, 1);
  idle(input, t += 600'000'000);  // 5.6 s: lost since 0.5 s, so past the 5 s reopen delay
  EXPECT_EQ(opened, 2);
  EXPECT_EQ(count(log(), "reopening scripted"), 1) << log();
  // Still absent until a frame comes, and the loss is not said again.
  EXPECT_EQ(input.devices(),
            (std::vector<control::DevicePresence>{
                {"camera.flashlight", false, "no frame for 500 ms from scripted"}}));
  idle(input, t += 1'000'000'000);
  EXPECT_EQ(count(log(), "no frame for"), 1) << log();
  EXPECT_EQ(opened, 2);
  feed(input, cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(30)), t += kFrameNs);
  EXPECT_EQ(input.devices(), (std::vector<control::DevicePresence>{{"camera.flashlight", true}}));
}

TEST_F(CameraInputTest, UnopenableSourceIsAbsentAndRetried) {
  int attempts = 0;
  CameraInput input(
      config_,
      [&]() -> std::unique_ptr<camera::FrameSource> {
        ++attempts;
        throw std::runtime_error("libcamera: no camera found");
      },
      0);
  EXPECT_EQ(input.devices(), (std::vector<control::DevicePresence>{
                                 {"camera.flashlight", false, "libcamera: no camera found"}}));
  ASSERT_TRUE(input.next_deadline_ns());
  idle(input, *input.next_deadline_ns() - 1);
  EXPECT_EQ(attempts, 1);
  idle(input, *input.next_deadline_ns());
  EXPECT_EQ(attempts, 2);
  EXPECT_EQ(count(log(), "no camera found"), 1) << log();
}

// source = "libcamera" with no camera plugin installed: the daemon's own opener says so once,
// the camera is listed absent, and the input keeps serving (retrying) instead of failing.
TEST_F(CameraInputTest, MissingCameraPluginIsAbsentWithTheReason) {
  const std::string missing = std::string(HATCHLIGHT_BINARY_DIR) + "/no-such-camera-plugin.so";
  setenv("HATCHLIGHT_CAMERA_PLUGIN", missing.c_str(), 1);
  config_.source = camera::CameraConfig::Source::Libcamera;
  CameraInput input(
      config_, [this] { return camera::open_frame_source(config_, 0); }, 0);
  const std::vector<control::DevicePresence> devices = input.devices();
  ASSERT_EQ(devices.size(), 1u);
  EXPECT_EQ(devices[0].name, "camera.flashlight");
  EXPECT_FALSE(devices[0].connected);
  // The renderer's `ctl status` shows this reason (devices_absent_why).
  EXPECT_TRUE(devices[0].absent_reason.starts_with("camera plugin " + missing + ": not installed"))
      << devices[0].absent_reason;
  idle(input, *input.next_deadline_ns());
  unsetenv("HATCHLIGHT_CAMERA_PLUGIN");
  EXPECT_EQ(count(log(), "camera.flashlight absent (camera plugin " + missing + ": not installed"),
            1)
      << log();
}

}  // namespace
}  // namespace hatchlight::inputd

namespace hatchlight::inputd {
namespace {

// The shipped config binds the camera's inputs beside the knobs; the knobs' start values must
// still be what is sent first (bindings are read in name order: flashlight_* before knob*).
TEST(ShippedCameraBindings, KeepTheKnobsStartValues) {
  auto mapping = mapping::Mapping::load(HATCHLIGHT_SOURCE_DIR "/config/inputd.toml");
  ASSERT_TRUE(mapping) << mapping.error().describe();
  EXPECT_TRUE(mapping.value().maps("flashlight_azimuth"));
  EXPECT_TRUE(mapping.value().maps("flashlight_elevation"));
  const control::Update state = mapping.value().full_state();
  EXPECT_EQ(value_of(state, "light.azimuth"), 35.0);
  EXPECT_EQ(value_of(state, "light.elevation"), 60.0);
}

}  // namespace
}  // namespace hatchlight::inputd
