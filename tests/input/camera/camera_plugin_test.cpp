// The camera plugin loader (camera/camera_plugin.h) against modules the tests build: a fake
// plugin of synthetic frames (loads, frames arrive, close runs), the same claiming another ABI,
// lacking the entry or its library (refused, saying why), a missing module (absent, saying
// why); and the real libcamera plugin, which must load here (no camera in CI: opening it is
// skipped).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <dlfcn.h>
#include <poll.h>

#include "camera/camera_config.h"
#include "camera/camera_plugin.h"
#include "camera/open_frame_source.h"

namespace hatchlight::camera {
namespace {

constexpr int kWidthPx = 8;
constexpr int kHeightPx = 4;

// How many handles the fake module has open now (its close() counts down).
int live_fake_handles() {
  void* module = dlopen(FAKE_CAMERA_PLUGIN, RTLD_NOW | RTLD_NOLOAD);
  if (module == nullptr) return -1;
  auto count = reinterpret_cast<int (*)()>(dlsym(module, "fake_camera_plugin_live_handles"));
  const int live = count ? count() : -1;
  dlclose(module);
  return live;
}

std::string load_error(const std::string& path) {
  try {
    CameraPlugin::load(path);
  } catch (const CameraPluginUnavailable& error) {
    return error.what();
  }
  return "";
}

// Points $HATCHLIGHT_CAMERA_PLUGIN at `path` for one test.
class PluginPath {
 public:
  explicit PluginPath(const char* path) { setenv("HATCHLIGHT_CAMERA_PLUGIN", path, 1); }
  ~PluginPath() { unsetenv("HATCHLIGHT_CAMERA_PLUGIN"); }
};

TEST(CameraPlugin, FakePluginDeliversFramesIntoTheCallersBufferAndCloses) {
  PluginPath path(FAKE_CAMERA_PLUGIN);
  {
    std::unique_ptr<FrameSource> source =
        open_camera_plugin({.camera_id = "", .width_px = kWidthPx, .height_px = kHeightPx});
    EXPECT_EQ(live_fake_handles(), 1);
    EXPECT_NE(source->description().find("fake camera"), std::string::npos)
        << source->description();
    for (int n = 0; n < 3; ++n) {
      pollfd entry{source->fd(), POLLIN, 0};
      ASSERT_EQ(poll(&entry, 1, 1000), 1) << "the wake fd never became readable";
      const FrameRead read = source->read();
      ASSERT_EQ(read.status, FrameRead::Status::Frame) << read.error;
      ASSERT_EQ(read.frame.bgr.type(), CV_8UC3);
      ASSERT_EQ(read.frame.bgr.cols, kWidthPx);
      ASSERT_EQ(read.frame.bgr.rows, kHeightPx);
      EXPECT_EQ(read.frame.t_ns, 1'000'000 + n * 1'000'000);
      EXPECT_EQ(read.frame.bgr.at<cv::Vec3b>(3, 5), cv::Vec3b(5 + n, 3, n)) << "frame " << n;
    }
  }
  EXPECT_EQ(live_fake_handles(), 0) << "closing the source did not close the plugin's handle";
}

TEST(CameraPlugin, AFailedOpenPassesThePluginsReason) {
  PluginPath path(FAKE_CAMERA_PLUGIN);
  try {
    open_camera_plugin({.camera_id = "", .width_px = 0, .height_px = kHeightPx});
    FAIL() << "opened a camera the plugin refused";
  } catch (const CameraPluginUnavailable& error) {
    FAIL() << "the module is fine; only its camera is missing: " << error.what();
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "fake camera: no camera of 0x4");
  }
}

TEST(CameraPlugin, AnotherAbiVersionIsRefusedSayingBoth) {
  const std::string error = load_error(FAKE_CAMERA_PLUGIN_OTHER_ABI);
  EXPECT_NE(error.find("speaks camera plugin ABI 99, this program ABI " +
                       std::to_string(HL_CAMERA_PLUGIN_ABI_VERSION)),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("deploy/build-camera-plugin.sh"), std::string::npos) << error;
}

TEST(CameraPlugin, AModuleWithoutTheEntryIsRefused) {
  const std::string error = load_error(FAKE_CAMERA_PLUGIN_NO_ENTRY);
  EXPECT_NE(error.find("not a Hatchlight camera plugin (no hatchlight_camera_plugin symbol)"),
            std::string::npos)
      << error;
}

TEST(CameraPlugin, AModuleWhoseLibraryIsMissingSaysWhichLibrary) {
  const std::string error = load_error(FAKE_CAMERA_PLUGIN_MISSING_LIBRARY);
  EXPECT_NE(error.find("cannot be loaded: libfake_camera_dependency.so"), std::string::npos)
      << error;
}

TEST(CameraPlugin, AMissingModuleIsAbsentWithTheReason) {
  const std::string missing = std::string(HATCHLIGHT_BINARY_DIR) + "/no-such-camera-plugin.so";
  const std::string error = load_error(missing);
  EXPECT_NE(error.find("camera plugin " + missing + ": not installed"), std::string::npos) << error;
}

TEST(CameraPlugin, TheDaemonsLibcameraSourceReportsAMissingPlugin) {
  const std::string missing = std::string(HATCHLIGHT_BINARY_DIR) + "/no-such-camera-plugin.so";
  PluginPath path(missing.c_str());
  CameraConfig config;
  config.source = CameraConfig::Source::Libcamera;
  try {
    open_frame_source(config, 0);
    FAIL() << "opened a camera without its plugin";
  } catch (const CameraPluginUnavailable& error) {
    EXPECT_NE(std::string(error.what()).find("not installed"), std::string::npos) << error.what();
  }
}

TEST(CameraPlugin, TheDefaultPathIsTheInstalledPlugin) {
  unsetenv("HATCHLIGHT_CAMERA_PLUGIN");
  EXPECT_EQ(camera_plugin_path(),
            std::string(HATCHLIGHT_CAMERA_PLUGIN_DIR) + "/hatchlight-camera-libcamera.so");
}

// [camera] source = "file" plays through the file plugin (videoio), which hatchlight-inputd
// ships: without it the camera is absent with the plugin's path and what to do, as for
// libcamera's.
TEST(CameraFilePlugin, TheDaemonsFileSourceReportsAMissingPlugin) {
  const char* built = std::getenv("HATCHLIGHT_CAMERA_FILE_PLUGIN");
  ASSERT_NE(built, nullptr) << "the tests name this build's file camera plugin";
  const std::string built_path = built;
  const std::string missing = std::string(HATCHLIGHT_BINARY_DIR) + "/no-such-file-plugin.so";
  setenv("HATCHLIGHT_CAMERA_FILE_PLUGIN", missing.c_str(), 1);
  CameraConfig config;
  config.source = CameraConfig::Source::File;
  config.path = "clip.mp4";
  std::string error;
  try {
    open_frame_source(config, 0);
  } catch (const CameraPluginUnavailable& unavailable) {
    error = unavailable.what();
  }
  setenv("HATCHLIGHT_CAMERA_FILE_PLUGIN", built_path.c_str(), 1);
  EXPECT_EQ(error, "camera plugin " + missing +
                       ": not installed (reinstall hatchlight-inputd, which ships it)");
  unsetenv("HATCHLIGHT_CAMERA_FILE_PLUGIN");
  EXPECT_EQ(camera_plugin_path(kFilePlugin),
            std::string(HATCHLIGHT_CAMERA_PLUGIN_DIR) + "/hatchlight-camera-file.so");
  setenv("HATCHLIGHT_CAMERA_FILE_PLUGIN", built_path.c_str(), 1);
}

// A plugin built before open_file was appended (its table ends at close) still loads and opens
// its camera: the appended opener is looked for only within the table's own size.
TEST(CameraPlugin, APluginOfTheFirstTableStillOpensItsCamera) {
  PluginPath path(FAKE_CAMERA_PLUGIN_FIRST_TABLE);
  std::unique_ptr<FrameSource> source =
      open_camera_plugin({.camera_id = "", .width_px = kWidthPx, .height_px = kHeightPx});
  pollfd entry{source->fd(), POLLIN, 0};
  ASSERT_EQ(poll(&entry, 1, 1000), 1);
  EXPECT_EQ(source->read().status, FrameRead::Status::Frame);
  try {
    PluginFrameSource player(
        CameraPlugin::load(FAKE_CAMERA_PLUGIN_FIRST_TABLE),
        hl_camera_file_settings{.path = "x.mp4", .frames_per_s = 0, .loop = 1});
    FAIL() << "a table without open_file played a file";
  } catch (const CameraPluginUnavailable& error) {
    EXPECT_NE(std::string(error.what()).find("plays no recordings"), std::string::npos)
        << error.what();
  }
}

// Each plugin has one opener: the file one is refused as a camera, the fake camera as a player.
TEST(CameraFilePlugin, APluginWithoutTheAskedOpenerSaysSo) {
  const std::shared_ptr<const CameraPlugin> file =
      CameraPlugin::load(camera_plugin_path(kFilePlugin), kFilePlugin);
  try {
    PluginFrameSource source(file,
                             hl_camera_settings{.camera_id = "", .width_px = 8, .height_px = 4});
    FAIL() << "the file plugin opened a camera";
  } catch (const CameraPluginUnavailable& error) {
    EXPECT_NE(std::string(error.what()).find("opens no camera"), std::string::npos) << error.what();
  }
  try {
    PluginFrameSource source(
        CameraPlugin::load(FAKE_CAMERA_PLUGIN),
        hl_camera_file_settings{.path = "x.mp4", .frames_per_s = 0, .loop = 1});
    FAIL() << "the fake camera plugin played a file";
  } catch (const CameraPluginUnavailable& error) {
    EXPECT_NE(std::string(error.what()).find("plays no recordings"), std::string::npos)
        << error.what();
  }
}

#ifdef LIBCAMERA_CAMERA_PLUGIN
TEST(LibcameraPlugin, LoadsAndSpeaksThisAbi) {
  const std::shared_ptr<const CameraPlugin> plugin = CameraPlugin::load(LIBCAMERA_CAMERA_PLUGIN);
  EXPECT_EQ(plugin->table().abi_version, HL_CAMERA_PLUGIN_ABI_VERSION);
  EXPECT_EQ(plugin->name().rfind("libcamera ", 0), 0u) << plugin->name();
}

TEST(LibcameraPlugin, DeliversBgrFramesFromTheFirstCamera) {
  PluginPath path(LIBCAMERA_CAMERA_PLUGIN);
  std::unique_ptr<FrameSource> source;
  try {
    source = open_camera_plugin({.camera_id = "", .width_px = 640, .height_px = 480});
  } catch (const CameraPluginUnavailable& error) {
    FAIL() << error.what();
  } catch (const std::runtime_error& error) {
    GTEST_SKIP() << "needs a camera: the libcamera plugin loaded but found none (" << error.what()
                 << ")";
  }
  FrameRead read;
  for (int tries = 0; tries < 20 && read.status != FrameRead::Status::Frame; ++tries) {
    pollfd entry{source->fd(), POLLIN, 0};
    if (poll(&entry, 1, 2000) == 1) read = source->read();
  }
  ASSERT_EQ(read.status, FrameRead::Status::Frame) << read.error;
  EXPECT_EQ(read.frame.bgr.type(), CV_8UC3);
  EXPECT_GT(read.frame.t_ns, 0);
}
#else
TEST(LibcameraPlugin, LoadsAndSpeaksThisAbi) {
  GTEST_SKIP() << "the libcamera plugin is not built here (pkg-config libcamera not found)";
}
#endif

}  // namespace
}  // namespace hatchlight::camera
