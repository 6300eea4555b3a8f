#pragma once
// Frames from a video file or an image sequence ("shots/frame-%04d.png"), through OpenCV's
// VideoCapture, paced at a frame rate (the file's own when it has one and none is given) so
// it plays like a live camera. At the end it starts again when looping, else reports Ended.
// Built only into the file camera plugin (hatchlight-camera-file.so): the programs never link
// videoio.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/videoio.hpp>

#include "camera/frame_pacer.h"
#include "camera/frame_source.h"

namespace hatchlight::camera {

class VideoFileSource : public FrameSource {
 public:
  // Throws std::runtime_error naming `path` when it cannot be opened or holds no frame.
  VideoFileSource(const std::string& path, std::optional<double> frames_per_s, bool loop);
  int fd() const override { return pacer_->fd(); }
  FrameRead read() override;
  const std::string& description() const override { return description_; }
  // The first frame's size, read when opening: every frame is expected to have it.
  cv::Size frame_size() const { return frame_size_; }

 private:
  cv::VideoCapture capture_;
  std::unique_ptr<FramePacer> pacer_;
  bool loop_;
  cv::Mat first_frame_;           // read when opening, delivered by the first read()
  std::int64_t frames_read_ = 0;  // since the last rewind
  cv::Size frame_size_;
  std::string description_;
};

}  // namespace hatchlight::camera
