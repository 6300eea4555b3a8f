#pragma once
// Frames from a camera through libcamera (0.0.3 API). Device code only: configure a
// Viewfinder stream in RGB888 (BGR byte order, what OpenCV expects), allocate its buffers,
// mmap every dmabuf plane once, queue one request per buffer. libcamera completes requests on
// its own thread; the handler only moves the finished request onto a queue and writes an
// eventfd, so the daemon's poll() loop wakes, copies the pixels out (honouring the plane's
// offset, length and the stream's stride) and re-queues the request with its buffers.
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "camera/frame_source.h"
#include "control/util/unique_fd.h"

namespace libcamera {
class Camera;
class CameraManager;
class FrameBufferAllocator;
class Request;
class Stream;
}  // namespace libcamera

namespace hatchlight::camera {

struct LibcameraSettings {
  std::string camera_id;  // empty: the first camera libcamera lists
  int width_px = 640;
  int height_px = 480;
};

class LibcameraSource : public FrameSource {
 public:
  // Throws std::runtime_error (no camera, busy, format refused, allocation or mmap failed).
  explicit LibcameraSource(const LibcameraSettings& settings);
  ~LibcameraSource() override;
  int fd() const override { return wake_.get(); }
  FrameRead read() override;
  const std::string& description() const override { return description_; }

  // The ids libcamera sees (empty list: no camera), for tests and diagnostics.
  static std::vector<std::string> list_cameras();

 private:
  struct Mapping {
    void* address = nullptr;
    std::size_t length = 0;
  };
  void on_request_completed(libcamera::Request* request);  // libcamera's thread
  FrameRead copy_out(libcamera::Request* request);

  std::unique_ptr<libcamera::CameraManager> manager_;
  std::shared_ptr<libcamera::Camera> camera_;
  std::unique_ptr<libcamera::FrameBufferAllocator> allocator_;
  libcamera::Stream* stream_ = nullptr;
  std::vector<std::unique_ptr<libcamera::Request>> requests_;
  std::vector<std::pair<int, Mapping>> mappings_;  // dmabuf fd → its mapping, once per fd
  int width_px_ = 0;
  int height_px_ = 0;
  int stride_bytes_ = 0;
  bool started_ = false;

  control::UniqueFd wake_;  // eventfd: completed requests are waiting
  std::mutex completed_mutex_;
  std::deque<libcamera::Request*> completed_;  // guarded by completed_mutex_
  std::string description_;
};

}  // namespace hatchlight::camera
