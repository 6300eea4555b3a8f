#include "video_file_source.h"

#include <stdexcept>

#include "control/util/monotonic_clock.h"

namespace hatchlight::camera {

namespace {
// A file that reports no frame rate plays at this unless one is configured.
constexpr double kFallbackFramesPerS = 30.0;
}  // namespace

VideoFileSource::VideoFileSource(const std::string& path, std::optional<double> frames_per_s,
                                 bool loop)
    : loop_(loop), description_("file " + path) {
  // An explicit backend: CAP_ANY also tries GStreamer and the camera backends for a path that
  // does not open (slow, and it enumerates USB devices, leaking in libusb).
  const int backend = path.find('%') != std::string::npos ? cv::CAP_IMAGES : cv::CAP_FFMPEG;
  try {
    if (!capture_.open(path, backend) || !capture_.isOpened()) {
      throw std::runtime_error(path + ": cannot open as a video or image sequence");
    }
    // The first frame now: its size is the stream's (the caller's buffers are made for it).
    if (!capture_.read(first_frame_) || first_frame_.empty()) {
      throw std::runtime_error(path + ": no frame could be read");
    }
  } catch (const cv::Exception& error) {  // a decoder choking on a corrupt file
    throw std::runtime_error(path + ": " + error.what());
  }
  frame_size_ = first_frame_.size();
  frames_read_ = 1;
  double rate = frames_per_s.value_or(capture_.get(cv::CAP_PROP_FPS));
  if (!(rate > 0.0 && rate <= 1000.0)) rate = kFallbackFramesPerS;
  pacer_ = std::make_unique<FramePacer>(rate);
}

FrameRead VideoFileSource::read() {
  if (pacer_->take_ticks() == 0) return {};
  FrameRead read;
  cv::Mat frame;
  if (!first_frame_.empty()) {  // read when opening, counted then
    read.status = FrameRead::Status::Frame;
    read.frame.bgr = std::move(first_frame_);
    first_frame_ = cv::Mat();
    read.frame.t_ns = static_cast<std::int64_t>(control::monotonic_ns());
    return read;
  }
  bool got = false;
  try {
    got = capture_.read(frame);
    if (!got && loop_ && frames_read_ > 0) {
      capture_.set(cv::CAP_PROP_POS_FRAMES, 0);
      frames_read_ = 0;
      got = capture_.read(frame);
    }
  } catch (const cv::Exception& error) {  // a decoder choking on a corrupt frame
    read.status = FrameRead::Status::Failed;
    read.error = description_ + ": " + error.what();
    return read;
  }
  if (!got) {
    read.status = loop_ && frames_read_ == 0 ? FrameRead::Status::Failed : FrameRead::Status::Ended;
    read.error =
        description_ +
        (read.status == FrameRead::Status::Ended ? ": end of file" : ": no frame could be read");
    return read;
  }
  ++frames_read_;
  read.status = FrameRead::Status::Frame;
  read.frame.bgr = std::move(frame);
  read.frame.t_ns = static_cast<std::int64_t>(control::monotonic_ns());
  return read;
}

}  // namespace hatchlight::camera
