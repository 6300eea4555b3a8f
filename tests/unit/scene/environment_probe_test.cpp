// [environment] in scene files: probes load (equirectangular PNG and .hdr, six cube faces,
// 8- and 16-bit PNG decoded from sRGB), and every bad probe is an error naming the scene's
// line, environment.probe and the probe's path. The files are made here, in a temp folder.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "image/image_files.h"
#include "image/radiance_hdr.h"
#include "scene/radiance_probe.h"
#include "scene/scene.h"

namespace hatchlight::scene {
namespace {

namespace fs = std::filesystem;

class EnvironmentProbe : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("hatchlight_probe_" + std::to_string(getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary) << bytes;
  }

  // An 8-bit sRGB PNG, every texel `grey` but column `bright_column` (255), through the
  // project's writer; `noisy`: texels of no pattern instead (a file that barely compresses).
  std::string png(const std::string& name, int width, int height, uint8_t grey,
                  int bright_column = -1, bool noisy = false) const {
    std::vector<uint8_t> rgba(size_t(width) * size_t(height) * 4, 255);
    for (size_t i = 0; i < size_t(width) * size_t(height); ++i) {
      const bool bright = int(i % size_t(width)) == bright_column;
      for (int c = 0; c < 3; ++c) {
        const size_t at = i * 4 + size_t(c);
        rgba[at] = noisy ? uint8_t((at * 2654435761u) >> 24) : bright ? 255 : grey;
      }
    }
    const std::vector<uint8_t> bytes = image::encode_png_rgb(rgba, width, height);
    write(name, std::string(bytes.begin(), bytes.end()));
    return name;
  }

  // A flat (unencoded) RGBE .hdr, every texel the four bytes given.
  std::string hdr(const std::string& name, int width, int height, const uint8_t rgbe[4]) const {
    std::string bytes = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y " + std::to_string(height) +
                        " +X " + std::to_string(width) + "\n";
    for (int i = 0; i < width * height; ++i) bytes.append(reinterpret_cast<const char*>(rgbe), 4);
    write(name, bytes);
    return name;
  }

  // A scene with [environment] `table` (its probe at line 6).
  Scene load(const std::string& table) const {
    const std::string scene = path("scene.toml");
    write("scene.toml",
          "[camera]\neye_m = [0, 2, 5]\n[[object]]\nmesh = \"disc\"\n[environment]\n" + table);
    return load_scene_file(scene);
  }

  // The error after "SCENE" (":6: environment.probe: ...").
  std::string error(const std::string& table) const {
    try {
      load(table);
    } catch (const SceneError& e) {
      const std::string message = e.what(), scene = path("scene.toml");
      EXPECT_EQ(message.rfind(scene + ":", 0), 0u) << message;
      return message.substr(scene.size());
    }
    ADD_FAILURE() << "no error for " << table;
    return {};
  }

  fs::path dir_;
};

constexpr double kPi = std::numbers::pi;
// The SH's L00 of a uniform radiance L: L x Y00 x 4π.
double uniform_l00(double radiance) { return radiance * 0.282095 * 4.0 * kPi; }

TEST_F(EnvironmentProbe, PngIsDecodedFromSrgbAndTheWindowSideIsBrighter) {
  png("room.png", 64, 32, 128, 16);  // column 16: azimuth ~92°, +x
  const Scene scene = load("probe = \"room.png\"\nintensity = 0.5\nrotate_deg = 0\n");
  ASSERT_TRUE(scene.environment);
  const Environment& environment = *scene.environment;
  EXPECT_EQ(environment.probe_path, path("room.png"));
  EXPECT_FLOAT_EQ(environment.intensity, 0.5f);
  EXPECT_TRUE(environment.irradiance_only);
  EXPECT_TRUE(environment.backdrop_tone.empty());
  // sRGB 128 is 0.2158 linear; the bright column adds 1/64 of the sphere's azimuths at 1.0.
  const double expected = uniform_l00(0.2158 * 63.0 / 64.0 + 1.0 / 64.0);
  EXPECT_NEAR(environment.radiance_sh[0].g, expected, 2e-3 * expected);
  const float east = radiance_luminance(sh_irradiance(environment.radiance_sh, {1, 0, 0}));
  const float west = radiance_luminance(sh_irradiance(environment.radiance_sh, {-1, 0, 0}));
  EXPECT_GT(east, 1.05f * west);
}

TEST_F(EnvironmentProbe, SixteenBitPngIsDecodedToo) {
  // 4 x 2, every texel 32768 of 65535 (sRGB-encoded, as an 8-bit file would be).
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  image.width = 4;
  image.height = 2;
  image.format = PNG_FORMAT_RGB | PNG_FORMAT_FLAG_LINEAR;
  std::vector<png_uint_16> texels(4 * 2 * 3, 32768);
  ASSERT_NE(png_image_write_to_file(&image, path("deep.png").c_str(), 0, texels.data(), 0, nullptr),
            0);
  const Scene scene = load("probe = \"deep.png\"\n");
  ASSERT_TRUE(scene.environment);
  // libpng wrote it linear (gAMA 1.0), so it reads back as 0.5.
  EXPECT_NEAR(scene.environment->radiance_sh[0].r, uniform_l00(0.5), 1e-3);
}

TEST_F(EnvironmentProbe, CubeFacesLoadAsTheSameSkyAsEquirect) {
  std::string faces = "probe = [";
  for (const char* face : {"px", "nx", "py", "ny", "pz", "nz"}) {
    faces += "\"" + png(std::string(face) + ".png", 8, 8, 200) + "\", ";
  }
  const Scene scene = load(faces + "]\nirradiance_only = false\n");
  ASSERT_TRUE(scene.environment);
  EXPECT_EQ(scene.environment->probe_path, path("px.png"));
  EXPECT_NEAR(scene.environment->radiance_sh[0].b, uniform_l00(0.5776), 1e-3);
  // The backdrop: every texel of it the probe's tone (0.5776 linear, intensity 1).
  ASSERT_EQ(scene.environment->backdrop_tone.size(),
            size_t(scene.environment->backdrop_width_texels) *
                size_t(scene.environment->backdrop_height_texels));
  for (uint8_t tone : scene.environment->backdrop_tone) ASSERT_EQ(tone, 147);
}

TEST_F(EnvironmentProbe, HdrLoadsWhereTheBuildReadsIt) {
  const uint8_t one[4] = {128, 128, 128, 129};  // (128.5 / 256) x 2^1 ≈ 1.004 (OpenCV's)
  hdr("sky.hdr", 16, 8, one);
  if (!image::decodes_radiance_hdr()) {
    EXPECT_NE(error("probe = \"sky.hdr\"\n").find("this build reads no .hdr"), std::string::npos);
    GTEST_SKIP() << "this build reads no .hdr (no OpenCV imgcodecs)";
  }
  const Scene scene = load("probe = \"sky.hdr\"\n");
  ASSERT_TRUE(scene.environment);
  EXPECT_NEAR(scene.environment->radiance_sh[0].r, uniform_l00(1.0), 0.01);
}

// The image codecs module (OpenCV imgcodecs, dlopened on first use) missing from an install: the
// .hdr probe's error names the scene's line, the probe and the module, and what to do.
TEST_F(EnvironmentProbe, HdrWithoutTheImageCodecsModuleNamesTheProbeAndTheModule) {
  if (!image::decodes_radiance_hdr()) GTEST_SKIP() << "this build reads no .hdr (no imgcodecs)";
  const uint8_t one[4] = {128, 128, 128, 129};
  hdr("sky.hdr", 16, 8, one);
  // This build's module (tests/build_tree_modules.cpp), put back afterwards.
  const char* built = std::getenv("HATCHLIGHT_IMAGE_CODECS_MODULE");
  ASSERT_NE(built, nullptr) << "the tests name this build's image codecs module";
  const std::string built_path = built;
  const std::string missing = path("no-such-image-codecs.so");
  setenv("HATCHLIGHT_IMAGE_CODECS_MODULE", missing.c_str(), 1);
  const std::string message = error("probe = \"sky.hdr\"\n");
  setenv("HATCHLIGHT_IMAGE_CODECS_MODULE", built_path.c_str(), 1);
  EXPECT_EQ(message.rfind(":6: environment.probe: " + path("sky.hdr") +
                              ": Radiance .hdr pixels are read by the image codecs: image codecs "
                              "module " +
                              missing + ": not installed (reinstall hatchlight-renderer",
                          0),
            0u)
      << message;
  // Once the module is back, the same probe loads: a missing module is not remembered.
  EXPECT_TRUE(load("probe = \"sky.hdr\"\n").environment);
}

TEST_F(EnvironmentProbe, BadProbesNameLineFieldAndPath) {
  png("good.png", 16, 8, 100);
  png("noisy.png", 64, 32, 0, -1, true);
  // Truncated: the first half of a good file (in its pixel data).
  {
    std::ifstream in(path("noisy.png"), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write("truncated.png", bytes.substr(0, bytes.size() / 2));
  }
  write("corrupt.png", "this is not a PNG file at all, just text");
  write("notes.jpg", "\xFF\xD8\xFF");
  png("wide.png", 100000, 1, 100);  // 10^5 px a side
  png("oblong.png", 8, 4, 100);
  png("small.png", 4, 4, 100);
  png("face.png", 8, 8, 100);
  const uint8_t one[4] = {128, 128, 128, 129}, huge[4] = {255, 255, 255, 255};
  hdr("garbage.hdr", 8, 4, huge);  // decodes to ~10^38
  write("big.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 100000\n");
  {
    hdr("full.hdr", 16, 8, one);
    std::ifstream in(path("full.hdr"), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write("truncated.hdr", bytes.substr(0, bytes.size() - 200));
  }
  write("sideways.hdr", "#?RADIANCE\n\n+X 8 -Y 4\n");
  write("xyze.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_xyze\n\n-Y 4 +X 8\n");

  const auto at = [&](const std::string& name) {
    return ":6: environment.probe: " + path(name) + ": ";
  };
  const std::string six = "expected a path or an array of six paths (+x, -x, +y, -y, +z, -z)";
  struct Case {
    std::string table;
    std::string expected;  // the error begins with this
  };
  std::vector<Case> cases = {
      {"probe = \"missing.png\"\n", at("missing.png") + "No such file or directory"},
      {"probe = \"truncated.png\"\n", at("truncated.png") + "corrupt or truncated PNG data"},
      {"probe = \"corrupt.png\"\n", at("corrupt.png") + "not a PNG file (no PNG signature)"},
      {"probe = \"notes.jpg\"\n", at("notes.jpg") + "expected a Radiance .hdr or a .png file"},
      {"probe = \"wide.png\"\n",
       at("wide.png") + "100000 x 1 px; at most 8192 px a side and 33554432 texels"},
      {"probe = \"big.hdr\"\n",
       at("big.hdr") + "100000 x 100000 px; at most 8192 px a side and 33554432 texels"},
      {"probe = \"sideways.hdr\"\n", at("sideways.hdr") + "Radiance resolution line \"+X 8 -Y 4\""},
      {"probe = \"xyze.hdr\"\n", at("xyze.hdr") + "Radiance FORMAT=32-bit_rle_xyze is not read"},
      {"probe = \".\"\n", ":6: environment.probe: " + path(".") + ": expected a Radiance"},
      {"probe = \"" + path("good.png") + "/\"\n", ":6: environment.probe: "},
      {"probe = 5\n", ":6: environment.probe: " + six},
      {"probe = [\"good.png\"]\n", ":6: environment.probe: " + six},
      {"probe = [1, 2, 3, 4, 5, 6]\n", ":6: environment.probe: " + six},
      {"intensity = 1\n", ":5: environment.probe: missing; " + six},
      {"probe = \"good.png\"\nintensity = \"bright\"\n", ":7: environment.intensity: "},
      {"probe = \"good.png\"\nintensity = 1000.0\n",
       ":7: environment.intensity: must be a number in [0, 100]"},
      {"probe = \"good.png\"\nrotate_deg = 400.0\n", ":7: environment.rotate_deg: "},
      {"probe = \"good.png\"\nirradiance_only = 1\n", ":7: environment.irradiance_only: "},
      {"probe = \"good.png\"\ncolour = 1\n", ":7: environment.colour: unknown field"},
      {"probe = [\"face.png\", \"face.png\", \"oblong.png\", \"face.png\", \"face.png\", "
       "\"face.png\"]\n",
       at("oblong.png") + "a cube face must be square (this one is 8 x 4 px)"},
      {"probe = [\"face.png\", \"face.png\", \"face.png\", \"small.png\", \"face.png\", "
       "\"face.png\"]\n",
       at("small.png") + "every cube face must be the size of the first (8 px a side"},
  };
  if (image::decodes_radiance_hdr()) {
    cases.push_back({"probe = \"garbage.hdr\"\n",
                     at("garbage.hdr") + "texel (0, 0) is brighter than 10^12 (garbage)"});
    cases.push_back(
        {"probe = \"truncated.hdr\"\n", at("truncated.hdr") + "corrupt or truncated Radiance"});
  }
  for (const Case& c : cases) {
    const std::string message = error(c.table);
    EXPECT_EQ(message.rfind(c.expected, 0), 0u) << c.table << "gave: " << message;
  }
}

TEST(RadianceCheck, NanInfiniteAndNegativeTexelsAreFound) {
  // An RGBE file cannot hold these (unsigned mantissas, finite exponents); the check stands
  // between any decoder and the projection all the same.
  RadianceProbe probe{ProbeLayout::Equirect, 4, 2, std::vector<glm::vec3>(8, glm::vec3(0.5f))};
  EXPECT_EQ(find_bad_radiance(probe), "");
  probe.radiance[5].g = std::nanf("");
  EXPECT_EQ(find_bad_radiance(probe), "texel (1, 1) is NaN");
  probe.radiance[5].g = INFINITY;
  EXPECT_EQ(find_bad_radiance(probe), "texel (1, 1) is infinite");
  probe.radiance[5].g = 0.5f;
  probe.radiance[2].b = -0.01f;
  EXPECT_EQ(find_bad_radiance(probe), "texel (2, 0) is negative");
  RadianceProbe cube{ProbeLayout::Cube, 2, 2, std::vector<glm::vec3>(24, glm::vec3(1.0f))};
  cube.radiance[9].r = -1.0f;
  EXPECT_EQ(find_bad_radiance(cube), "texel (1, 0) of face +y is negative");
}

}  // namespace
}  // namespace hatchlight::scene
