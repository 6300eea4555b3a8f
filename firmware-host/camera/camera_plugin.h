#pragma once
// The camera plugins (camera_plugin_abi.h) loaded at run time: the libcamera frame source is a
// module of its own, hatchlight-camera-libcamera.so, so neither program links libcamera and a
// board may carry a plugin built against its own libcamera; the recorded one (a video file or
// image sequence played as a camera), hatchlight-camera-file.so, so OpenCV's videoio and its
// codecs (ffmpeg, GStreamer, GDAL: tens of MB resident) are mapped only by a process that
// plays a recording. dlopen, the ABI check and the C table become a FrameSource like the
// others; every way a plugin can be missing is one error that says why (not installed, its
// library missing, another ABI), which the daemon reports as the camera being absent while
// everything else runs.
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>

#include "camera/camera_plugin_abi.h"
#include "camera/frame_source.h"

namespace hatchlight::camera {

// The plugin cannot be used: `what()` says which file and why.
class CameraPluginUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Which plugin: where it is looked for and what to do when it cannot be used.
struct CameraPluginKind {
  const char* path_variable;  // the environment variable that overrides the path
  const char* file_name;      // in HATCHLIGHT_CAMERA_PLUGIN_DIR
  const char* not_installed;  // what to do when the file is not there
  const char* other_release;  // ... when it speaks another ABI or its table is short
};
// hatchlight-camera-libcamera.so ($HATCHLIGHT_CAMERA_PLUGIN), package
// hatchlight-camera-libcamera.
extern const CameraPluginKind kLibcameraPlugin;
// hatchlight-camera-file.so ($HATCHLIGHT_CAMERA_FILE_PLUGIN), shipped in hatchlight-inputd.
extern const CameraPluginKind kFilePlugin;

// $<kind.path_variable> when set (a technician's, a test's or the build tree's module), else
// HATCHLIGHT_CAMERA_PLUGIN_DIR/<kind.file_name> (/usr/lib/<multiarch>/hatchlight).
std::string camera_plugin_path(const CameraPluginKind& kind = kLibcameraPlugin);

// A loaded module whose table passed the ABI check; stays mapped for the process's life
// (RTLD_NODELETE: libcamera keeps static state and threads that must not be unmapped).
class CameraPlugin {
 public:
  // Throws CameraPluginUnavailable; `kind` words its hints.
  static std::shared_ptr<const CameraPlugin> load(const std::string& path,
                                                  const CameraPluginKind& kind = kLibcameraPlugin);
  const std::string& path() const { return path_; }
  const std::string& name() const { return name_; }  // "libcamera 0.0.3 (built against 0.0.3)"
  const hl_camera_plugin& table() const { return *table_; }

  CameraPlugin(std::string path, const hl_camera_plugin* table);

 private:
  std::string path_;
  std::string name_;
  const hl_camera_plugin* table_;
};

class PluginFrameSource : public FrameSource {
 public:
  // Throws std::runtime_error with the plugin's reason (no camera, busy, format refused; a
  // file that cannot be played), CameraPluginUnavailable when the plugin has no such opener.
  PluginFrameSource(std::shared_ptr<const CameraPlugin> plugin, const hl_camera_settings& settings);
  PluginFrameSource(std::shared_ptr<const CameraPlugin> plugin,
                    const hl_camera_file_settings& settings);
  ~PluginFrameSource() override;
  PluginFrameSource(const PluginFrameSource&) = delete;
  PluginFrameSource& operator=(const PluginFrameSource&) = delete;

  int fd() const override { return stream_.wake_fd; }
  FrameRead read() override;
  const std::string& description() const override { return description_; }

 private:
  // Checks what the opener delivered; throws (closing the handle) when it is unusable.
  void check_stream();

  std::shared_ptr<const CameraPlugin> plugin_;
  hl_camera_handle* handle_ = nullptr;
  hl_camera_stream stream_ = {};
  cv::Mat next_;  // the next frame's pixels, allocated before the plugin fills them
  std::string description_;
};

// The plugin at camera_plugin_path() opened with `settings`. Throws CameraPluginUnavailable
// (no usable module) or std::runtime_error (the module found no usable camera).
std::unique_ptr<FrameSource> open_camera_plugin(const hl_camera_settings& settings);

// The recording `settings.path` through the file plugin at camera_plugin_path(kFilePlugin).
// Throws CameraPluginUnavailable (no usable module) or std::runtime_error naming the file (it
// cannot be opened or holds no frame).
std::unique_ptr<FrameSource> open_camera_file_plugin(const hl_camera_file_settings& settings);

}  // namespace hatchlight::camera
