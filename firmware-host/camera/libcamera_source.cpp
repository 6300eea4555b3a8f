#include "camera/libcamera_source.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <sys/eventfd.h>
#include <sys/mman.h>
#include <unistd.h>

#include <libcamera/libcamera.h>

#include "camera/plane_copy.h"

namespace hatchlight::camera {

namespace {

std::runtime_error failure(const std::string& what, int code) {
  return std::runtime_error("libcamera: " + what + ": " + std::strerror(code < 0 ? -code : code));
}

}  // namespace

std::vector<std::string> LibcameraSource::list_cameras() {
  libcamera::CameraManager manager;
  if (manager.start() != 0) return {};
  std::vector<std::string> ids;
  for (const std::shared_ptr<libcamera::Camera>& camera : manager.cameras())
    ids.push_back(camera->id());
  manager.stop();
  return ids;
}

LibcameraSource::LibcameraSource(const LibcameraSettings& settings)
    : manager_(std::make_unique<libcamera::CameraManager>()) {
  wake_.reset(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC));
  if (wake_.get() < 0) throw failure("eventfd", errno);
  if (int code = manager_->start(); code != 0) throw failure("camera manager did not start", code);
  const std::vector<std::shared_ptr<libcamera::Camera>> cameras = manager_->cameras();
  if (cameras.empty()) throw std::runtime_error("libcamera: no camera found");
  camera_ = settings.camera_id.empty() ? cameras.front() : manager_->get(settings.camera_id);
  if (!camera_)
    throw std::runtime_error("libcamera: no camera with id '" + settings.camera_id + "'");
  if (int code = camera_->acquire(); code != 0)
    throw failure("camera " + camera_->id() + " is busy", code);

  std::unique_ptr<libcamera::CameraConfiguration> config =
      camera_->generateConfiguration({libcamera::StreamRole::Viewfinder});
  if (!config || config->size() != 1)
    throw std::runtime_error("libcamera: no viewfinder configuration");
  libcamera::StreamConfiguration& stream_config = config->at(0);
  stream_config.pixelFormat = libcamera::formats::RGB888;
  stream_config.size = libcamera::Size(static_cast<unsigned>(settings.width_px),
                                       static_cast<unsigned>(settings.height_px));
  if (config->validate() == libcamera::CameraConfiguration::Invalid) {
    throw std::runtime_error("libcamera: camera refuses a viewfinder stream");
  }
  // validate() may have adjusted size or format; only the byte order matters to us.
  if (stream_config.pixelFormat != libcamera::formats::RGB888) {
    throw std::runtime_error("libcamera: camera offers " + stream_config.pixelFormat.toString() +
                             ", not RGB888 (BGR bytes)");
  }
  if (int code = camera_->configure(config.get()); code != 0) throw failure("configure", code);
  stream_ = stream_config.stream();
  width_px_ = static_cast<int>(stream_config.size.width);
  height_px_ = static_cast<int>(stream_config.size.height);
  stride_bytes_ = static_cast<int>(stream_config.stride);

  allocator_ = std::make_unique<libcamera::FrameBufferAllocator>(camera_);
  if (int count = allocator_->allocate(stream_); count <= 0)
    throw failure("buffer allocation", count);
  for (const std::unique_ptr<libcamera::FrameBuffer>& buffer : allocator_->buffers(stream_)) {
    for (const libcamera::FrameBuffer::Plane& plane : buffer->planes()) {
      const int fd = plane.fd.get();
      const std::size_t end = static_cast<std::size_t>(plane.offset) + plane.length;
      auto known = std::find_if(mappings_.begin(), mappings_.end(),
                                [&](const auto& m) { return m.first == fd; });
      if (known != mappings_.end() && known->second.length >= end) continue;
      // Map the whole dmabuf from 0 (offsets need not be page-aligned); planes that share a
      // dmabuf share its mapping.
      const off_t size = lseek(fd, 0, SEEK_END);
      const std::size_t length =
          std::max<std::size_t>(end, size > 0 ? static_cast<std::size_t>(size) : 0);
      void* address = mmap(nullptr, length, PROT_READ, MAP_SHARED, fd, 0);
      if (address == MAP_FAILED) throw failure("mmap of a frame buffer", errno);
      if (known != mappings_.end()) {
        munmap(known->second.address, known->second.length);
        known->second = {address, length};
      } else {
        mappings_.push_back({fd, {address, length}});
      }
    }
    std::unique_ptr<libcamera::Request> request = camera_->createRequest();
    if (!request) throw std::runtime_error("libcamera: cannot create a request");
    if (int code = request->addBuffer(stream_, buffer.get()); code != 0)
      throw failure("addBuffer", code);
    requests_.push_back(std::move(request));
  }

  camera_->requestCompleted.connect(this, &LibcameraSource::on_request_completed);
  if (int code = camera_->start(); code != 0) throw failure("start", code);
  started_ = true;
  for (const std::unique_ptr<libcamera::Request>& request : requests_) {
    if (int code = camera_->queueRequest(request.get()); code != 0)
      throw failure("queueRequest", code);
  }
  description_ = "libcamera " + camera_->id() + " " + std::to_string(width_px_) + "x" +
                 std::to_string(height_px_);
}

LibcameraSource::~LibcameraSource() {
  if (camera_) {
    if (started_) camera_->stop();  // cancels and completes every queued request
    camera_->requestCompleted.disconnect(this);
  }
  requests_.clear();
  for (auto& [fd, mapping] : mappings_) munmap(mapping.address, mapping.length);
  if (allocator_ && stream_) allocator_->free(stream_);
  allocator_.reset();
  if (camera_) camera_->release();
  camera_.reset();
  if (manager_) manager_->stop();
}

void LibcameraSource::on_request_completed(libcamera::Request* request) {
  // libcamera's thread: no copying, no waiting beyond this short lock.
  {
    std::lock_guard<std::mutex> lock(completed_mutex_);
    completed_.push_back(request);
  }
  const std::uint64_t one = 1;
  [[maybe_unused]] ssize_t written = write(wake_.get(), &one, sizeof one);
}

FrameRead LibcameraSource::read() {
  std::uint64_t count = 0;
  [[maybe_unused]] ssize_t drained = ::read(wake_.get(), &count, sizeof count);
  std::deque<libcamera::Request*> done;
  {
    std::lock_guard<std::mutex> lock(completed_mutex_);
    done.swap(completed_);
  }
  FrameRead newest;
  // Only the newest frame matters to a tracker; every request goes back to the camera.
  for (libcamera::Request* request : done) {
    if (request->status() == libcamera::Request::RequestCancelled) continue;  // stopping
    FrameRead read = copy_out(request);
    if (read.status == FrameRead::Status::Frame || newest.status != FrameRead::Status::Frame)
      newest = std::move(read);
    request->reuse(libcamera::Request::ReuseBuffers);
    if (int code = camera_->queueRequest(request); code != 0) {
      newest.status = FrameRead::Status::Failed;
      newest.error = "libcamera: queueRequest: " + std::string(std::strerror(-code));
    }
  }
  return newest;
}

FrameRead LibcameraSource::copy_out(libcamera::Request* request) {
  FrameRead read;
  libcamera::FrameBuffer* buffer = request->buffers().at(stream_);
  const libcamera::FrameMetadata& metadata = buffer->metadata();
  if (metadata.status != libcamera::FrameMetadata::FrameSuccess || buffer->planes().empty()) {
    read.status = FrameRead::Status::Failed;
    read.error = "libcamera: frame " + std::to_string(metadata.sequence) + " failed";
    return read;
  }
  const libcamera::FrameBuffer::Plane& plane = buffer->planes().front();
  auto mapping = std::find_if(mappings_.begin(), mappings_.end(),
                              [&](const auto& m) { return m.first == plane.fd.get(); });
  if (mapping == mappings_.end()) {
    read.status = FrameRead::Status::Failed;
    read.error = "libcamera: frame " + std::to_string(metadata.sequence) +
                 " is in a buffer that was never mapped";
    return read;
  }
  const PlaneLayout layout{
      .offset = plane.offset,
      .length = plane.length,
      .bytes_used = metadata.planes().empty() ? plane.length : metadata.planes()[0].bytesused,
      .width_px = width_px_,
      .height_px = height_px_,
      .stride_bytes = static_cast<std::size_t>(stride_bytes_)};
  std::string problem;
  std::optional<cv::Mat> pixels =
      copy_rgb888_plane(static_cast<const std::uint8_t*>(mapping->second.address),
                        mapping->second.length, layout, problem);
  if (!pixels) {
    read.status = FrameRead::Status::Failed;
    read.error = "libcamera: frame " + std::to_string(metadata.sequence) + ": " + problem;
    return read;
  }
  read.status = FrameRead::Status::Frame;
  read.frame.bgr = std::move(*pixels);  // a copy: the buffer goes back to the camera at once
  read.frame.t_ns = static_cast<std::int64_t>(metadata.timestamp);
  return read;
}

}  // namespace hatchlight::camera
