// Frame sources as the daemon's poll() loop uses them: readable fd, non-blocking read.
// Synthetic (paced, with a gap), image sequence through the file camera plugin (VideoCapture in
// hatchlight-camera-file.so, this build's: frames, end, loop, bad path).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <poll.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "camera/synthetic_source.h"
#include "camera/camera_plugin.h"
#include "control/util/monotonic_clock.h"

namespace hatchlight::camera {
namespace {

// Waits for the source's fd, then reads; NotReady when nothing came within `timeout_ms`.
FrameRead next(FrameSource& source, int timeout_ms = 1000) {
  pollfd entry{source.fd(), POLLIN, 0};
  if (poll(&entry, 1, timeout_ms) <= 0) return {};
  return source.read();
}

std::int64_t now_ns() { return static_cast<std::int64_t>(control::monotonic_ns()); }

TEST(SyntheticSource, DeliversPacedFramesWithTimestamps) {
  SyntheticSceneConfig config;
  config.frames_per_s = 100.0;
  config.dropout_every_frames = 0;
  SyntheticSource source(config, std::nullopt, now_ns());
  const std::int64_t start = now_ns();
  int frames = 0;
  std::int64_t last_t = 0;
  while (frames < 10) {
    FrameRead read = next(source);
    ASSERT_NE(read.status, FrameRead::Status::NotReady) << "no frame within a second";
    ASSERT_EQ(read.status, FrameRead::Status::Frame);
    EXPECT_EQ(read.frame.bgr.size(), cv::Size(640, 480));
    EXPECT_GT(read.frame.t_ns, last_t);
    last_t = read.frame.t_ns;
    ++frames;
  }
  // 10 frames at 100 frames/s: at least 90 ms (a timer cannot run early).
  EXPECT_GE(now_ns() - start, 90'000'000);
}

TEST(SyntheticSource, GapDeliversNothingThenFramesReturn) {
  SyntheticSceneConfig config;
  config.frames_per_s = 100.0;
  const std::int64_t start = now_ns();
  SyntheticSource source(config, FrameGap{0.0, 0.2}, start);
  FrameRead read;
  while (read.status != FrameRead::Status::Frame && now_ns() - start < 2'000'000'000)
    read = next(source);
  ASSERT_EQ(read.status, FrameRead::Status::Frame);
  EXPECT_GE(read.frame.t_ns - start, 200'000'000);
}

class ImageSequence : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("hl_camera_seq_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir_);
    for (int i = 0; i < 3; ++i) {
      cv::Mat frame(60, 80, CV_8UC3, cv::Scalar(10, 20, 30));
      cv::circle(frame, {20 + 20 * i, 30}, 5, cv::Scalar(255, 255, 255), cv::FILLED);
      cv::imwrite((dir_ / ("frame-" + std::to_string(i) + ".png")).string(), frame);
    }
    pattern_ = (dir_ / "frame-%d.png").string();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::unique_ptr<FrameSource> play(bool loop) const {
    return open_camera_file_plugin(
        {.path = pattern_.c_str(), .frames_per_s = 200.0, .loop = loop ? 1 : 0});
  }
  std::filesystem::path dir_;
  std::string pattern_;
};

TEST_F(ImageSequence, PlaysEveryFrameThenEnds) {
  const std::unique_ptr<FrameSource> source = play(false);
  EXPECT_EQ(source->description(),
            "file " + pattern_ + " (plugin file (OpenCV " CV_VERSION " videoio))");
  for (int i = 0; i < 3; ++i) {
    FrameRead read = next(*source);
    ASSERT_EQ(read.status, FrameRead::Status::Frame) << "frame " << i << ": " << read.error;
    ASSERT_EQ(read.frame.bgr.size(), cv::Size(80, 60));
    // The disc moved 20 px per frame: the frames are the files, in order.
    EXPECT_EQ(read.frame.bgr.at<cv::Vec3b>(30, 20 + 20 * i), cv::Vec3b(255, 255, 255));
  }
  const FrameRead end = next(*source);
  EXPECT_EQ(end.status, FrameRead::Status::Ended);
  EXPECT_EQ(end.error, "file " + pattern_ + ": end of file");
}

TEST_F(ImageSequence, LoopsBackToTheFirstFrame) {
  const std::unique_ptr<FrameSource> source = play(true);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(next(*source).status, FrameRead::Status::Frame);
  FrameRead again = next(*source);
  ASSERT_EQ(again.status, FrameRead::Status::Frame) << again.error;
  EXPECT_EQ(again.frame.bgr.at<cv::Vec3b>(30, 20), cv::Vec3b(255, 255, 255));
}

// The stream's size is the first frame's (the caller's buffers are made for it): a frame of
// another size is refused, saying both sizes, and the source plays on.
TEST_F(ImageSequence, AFrameOfAnotherSizeIsRefusedNamingBoth) {
  cv::imwrite((dir_ / "frame-3.png").string(), cv::Mat(30, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
  const std::unique_ptr<FrameSource> source = play(true);
  for (int i = 0; i < 3; ++i) ASSERT_EQ(next(*source).status, FrameRead::Status::Frame);
  const FrameRead odd = next(*source);
  EXPECT_EQ(odd.status, FrameRead::Status::Failed);
  EXPECT_NE(odd.error.find("a 40x30 frame (type 16) in a recording of 80x60 8-bit BGR"),
            std::string::npos)
      << odd.error;
  EXPECT_EQ(next(*source).status, FrameRead::Status::Frame) << "looped back to the first";
}

TEST(VideoFileSource, BadPathIsNamed) {
  try {
    open_camera_file_plugin(
        {.path = "/nonexistent/clip-%04d.png", .frames_per_s = 30.0, .loop = 1});
    FAIL() << "opened a missing file";
  } catch (const CameraPluginUnavailable& error) {
    FAIL() << "the plugin is this build's; only the file is missing: " << error.what();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/clip-%04d.png"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace hatchlight::camera
