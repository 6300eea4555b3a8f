#include "camera/camera_plugin.h"

#include <array>
#include <cstddef>
#include <cstdlib>

#include <dlfcn.h>
#include <sys/stat.h>

namespace hatchlight::camera {
namespace {

constexpr std::size_t kPluginErrorBytes = 512;

std::string dl_error() {
  const char* error = dlerror();
  return error ? error : "unknown dlopen error";
}

}  // namespace

const CameraPluginKind kLibcameraPlugin{
    .path_variable = "HATCHLIGHT_CAMERA_PLUGIN",
    .file_name = "hatchlight-camera-libcamera.so",
    .not_installed =
        "install hatchlight-camera-libcamera, or build it with deploy/build-camera-plugin.sh",
    .other_release =
        "rebuild it for this release (deploy/build-camera-plugin.sh) or reinstall "
        "hatchlight-camera-libcamera"};

// Built and shipped with the daemon (hatchlight-inputd), so only a broken install lacks it.
const CameraPluginKind kFilePlugin{.path_variable = "HATCHLIGHT_CAMERA_FILE_PLUGIN",
                                   .file_name = "hatchlight-camera-file.so",
                                   .not_installed = "reinstall hatchlight-inputd, which ships it",
                                   .other_release = "reinstall hatchlight-inputd"};

std::string camera_plugin_path(const CameraPluginKind& kind) {
  if (const char* path = std::getenv(kind.path_variable); path && *path) return path;
  return std::string(HATCHLIGHT_CAMERA_PLUGIN_DIR) + "/" + kind.file_name;
}

CameraPlugin::CameraPlugin(std::string path, const hl_camera_plugin* table)
    : path_(std::move(path)), name_(table->name ? table->name : "unnamed"), table_(table) {}

std::shared_ptr<const CameraPlugin> CameraPlugin::load(const std::string& path,
                                                       const CameraPluginKind& kind) {
  const std::string which = "camera plugin " + path;
  struct stat info {};
  if (stat(path.c_str(), &info) != 0) {
    throw CameraPluginUnavailable(which + ": not installed (" + kind.not_installed + ")");
  }
  // dlopen's own message names what is missing, e.g. the libcamera the module was built
  // against: "libcamera.so.0.0.3: cannot open shared object file".
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
  if (module == nullptr) throw CameraPluginUnavailable(which + ": cannot be loaded: " + dl_error());
  auto entry = reinterpret_cast<hl_camera_plugin_entry>(dlsym(module, HL_CAMERA_PLUGIN_ENTRY));
  if (entry == nullptr) {
    dlclose(module);
    throw CameraPluginUnavailable(which + ": not a Hatchlight camera plugin (no " +
                                  HL_CAMERA_PLUGIN_ENTRY + " symbol)");
  }
  const hl_camera_plugin* table = entry();
  if (table == nullptr || table->abi_version != HL_CAMERA_PLUGIN_ABI_VERSION) {
    const std::string theirs = table ? std::to_string(table->abi_version) : "none";
    dlclose(module);
    throw CameraPluginUnavailable(
        which + ": speaks camera plugin ABI " + theirs + ", this program ABI " +
        std::to_string(HL_CAMERA_PLUGIN_ABI_VERSION) + "; " + kind.other_release);
  }
  // A table of this version built before open_file was appended ends at close; which opener
  // a plugin has is checked when it is used.
  if (table->struct_size < HL_CAMERA_PLUGIN_MIN_STRUCT_SIZE || !table->read || !table->close) {
    dlclose(module);
    throw CameraPluginUnavailable(which + ": its ABI " +
                                  std::to_string(HL_CAMERA_PLUGIN_ABI_VERSION) +
                                  " table is incomplete; " + kind.other_release);
  }
  // RTLD_NODELETE keeps the module mapped; the handle itself is not needed again.
  return std::make_shared<const CameraPlugin>(path, table);
}

PluginFrameSource::PluginFrameSource(std::shared_ptr<const CameraPlugin> plugin,
                                     const hl_camera_settings& settings)
    : plugin_(std::move(plugin)) {
  if (plugin_->table().open == nullptr) {
    throw CameraPluginUnavailable("camera plugin " + plugin_->path() + " (" + plugin_->name() +
                                  ") opens no camera");
  }
  std::array<char, kPluginErrorBytes> error{};
  handle_ = plugin_->table().open(&settings, &stream_, error.data(), error.size());
  if (handle_ == nullptr) {
    throw std::runtime_error(error[0] ? std::string(error.data())
                                      : plugin_->name() + ": could not open a camera");
  }
  check_stream();
}

PluginFrameSource::PluginFrameSource(std::shared_ptr<const CameraPlugin> plugin,
                                     const hl_camera_file_settings& settings)
    : plugin_(std::move(plugin)) {
  const hl_camera_plugin& table = plugin_->table();
  if (table.struct_size < offsetof(hl_camera_plugin, open_file) + sizeof(table.open_file) ||
      table.open_file == nullptr) {
    throw CameraPluginUnavailable("camera plugin " + plugin_->path() + " (" + plugin_->name() +
                                  ") plays no recordings");
  }
  std::array<char, kPluginErrorBytes> error{};
  handle_ = table.open_file(&settings, &stream_, error.data(), error.size());
  if (handle_ == nullptr) {
    throw std::runtime_error(error[0] ? std::string(error.data())
                                      : std::string(settings.path) + ": cannot be played");
  }
  check_stream();
}

void PluginFrameSource::check_stream() {
  if (stream_.width_px <= 0 || stream_.height_px <= 0 || stream_.wake_fd < 0) {
    const std::string size =
        std::to_string(stream_.width_px) + "x" + std::to_string(stream_.height_px);
    plugin_->table().close(handle_);
    handle_ = nullptr;
    throw std::runtime_error("camera plugin " + plugin_->path() + " opened a " + size +
                             " stream without a wake fd or size");
  }
  description_ = std::string(stream_.description ? stream_.description : plugin_->name()) +
                 " (plugin " + plugin_->name() + ")";
}

PluginFrameSource::~PluginFrameSource() {
  if (handle_) plugin_->table().close(handle_);
}

FrameRead PluginFrameSource::read() {
  if (next_.empty()) next_.create(stream_.height_px, stream_.width_px, CV_8UC3);
  hl_camera_frame frame{.bgr = next_.data,
                        .stride_bytes = next_.step[0],
                        .capacity_bytes = next_.step[0] * static_cast<std::size_t>(next_.rows),
                        .t_ns = 0};
  std::array<char, kPluginErrorBytes> error{};
  FrameRead read;
  switch (plugin_->table().read(handle_, &frame, error.data(), error.size())) {
    case HL_CAMERA_FRAME:
      read.status = FrameRead::Status::Frame;
      read.frame.bgr = std::move(next_);  // the next read allocates afresh
      next_ = cv::Mat();
      read.frame.t_ns = frame.t_ns;
      break;
    case HL_CAMERA_NOT_READY:
      read.status = FrameRead::Status::NotReady;
      break;
    case HL_CAMERA_ENDED:
      read.status = FrameRead::Status::Ended;
      read.error = error[0] ? error.data() : "the camera plugin's source ended";
      break;
    case HL_CAMERA_FAILED:
    default:
      read.status = FrameRead::Status::Failed;
      read.error = error[0] ? error.data() : "the camera plugin failed a read";
      break;
  }
  return read;
}

std::unique_ptr<FrameSource> open_camera_plugin(const hl_camera_settings& settings) {
  return std::make_unique<PluginFrameSource>(CameraPlugin::load(camera_plugin_path()), settings);
}

std::unique_ptr<FrameSource> open_camera_file_plugin(const hl_camera_file_settings& settings) {
  return std::make_unique<PluginFrameSource>(
      CameraPlugin::load(camera_plugin_path(kFilePlugin), kFilePlugin), settings);
}

}  // namespace hatchlight::camera
