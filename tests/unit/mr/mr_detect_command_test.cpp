// `hatchlight mr-detect` in-process: files in and out, and bad paths named.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "mr/mr_detect_command.h"

namespace hatchlight::mr {
namespace {

namespace fs = std::filesystem;

class MrDetectCommand : public testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hl_mr_" + std::to_string(getpid()));
    fs::create_directories(dir_);
    cv::Mat photo(120, 160, CV_8UC3, cv::Scalar(120, 150, 190));
    cv::Mat truth = cv::Mat::zeros(120, 160, CV_8UC1);
    cv::rectangle(truth, cv::Rect(40, 30, 70, 60), 255, cv::FILLED);
    photo.setTo(cv::Scalar(60, 75, 95), truth);
    cv::Mat estimate = cv::Mat::zeros(120, 160, CV_8UC1);
    cv::rectangle(estimate, cv::Rect(48, 34, 70, 60), 255, cv::FILLED);
    cv::imwrite(path("photo.png"), photo);
    cv::imwrite(path("estimate.png"), estimate);
    cv::imwrite(path("small.png"), cv::Mat::zeros(10, 10, CV_8UC1));
    std::ofstream(path("corrupt.jpg")) << "not a jpeg";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Runs the command; the error message, or "" when it succeeded.
  std::string run(std::vector<std::string> args) {
    CLI::App app;
    add_mr_detect_command(app);
    args.insert(args.begin(), "mr-detect");
    std::reverse(args.begin(), args.end());
    try {
      app.parse(args);
    } catch (const std::exception& error) {
      return error.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(MrDetectCommand, WritesTheMaskAndScale) {
  ASSERT_EQ(run({"--image", path("photo.png"), "--estimate", path("estimate.png"), "--out",
                 path("mask.png"), "--scale-out", path("rho.json")}),
            "");
  const cv::Mat mask = cv::imread(path("mask.png"), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(mask.type(), CV_8UC1);
  EXPECT_EQ(mask.at<std::uint8_t>(60, 75), 255);  // inside the real shadow
  EXPECT_EQ(mask.at<std::uint8_t>(60, 114), 0);   // estimated, but lit
  std::ifstream in(path("rho.json"));
  const nlohmann::json rho = nlohmann::json::parse(in);
  EXPECT_NEAR(rho["rho"]["r"].get<double>(), 95.0 / 190.0, 0.02);
  EXPECT_NEAR(rho["rho"]["b"].get<double>(), 60.0 / 120.0, 0.02);
}

TEST_F(MrDetectCommand, BadInputsAreNamed) {
  const std::string missing = run(
      {"--image", path("nope.jpg"), "--estimate", path("estimate.png"), "--out", path("m.png")});
  EXPECT_NE(missing.find(path("nope.jpg") + ": --image: no such file"), std::string::npos)
      << missing;
  const std::string corrupt = run(
      {"--image", path("corrupt.jpg"), "--estimate", path("estimate.png"), "--out", path("m.png")});
  EXPECT_NE(corrupt.find(path("corrupt.jpg") + ": --image: not a readable image"),
            std::string::npos)
      << corrupt;
  const std::string size =
      run({"--image", path("photo.png"), "--estimate", path("small.png"), "--out", path("m.png")});
  EXPECT_NE(size.find("--estimate is 10x10 but"), std::string::npos) << size;
  EXPECT_FALSE(fs::exists(path("m.png")));
}

// The photo is read through the image codecs module (dlopened on first use): without it, the
// error names the photo and the module, and nothing is written.
TEST_F(MrDetectCommand, AMissingImageCodecsModuleIsNamedWithThePhoto) {
  const char* built = std::getenv("HATCHLIGHT_IMAGE_CODECS_MODULE");
  ASSERT_NE(built, nullptr) << "the tests name this build's image codecs module";
  const std::string built_path = built;
  const std::string missing = path("no-such-image-codecs.so");
  setenv("HATCHLIGHT_IMAGE_CODECS_MODULE", missing.c_str(), 1);
  const std::string error = run(
      {"--image", path("photo.png"), "--estimate", path("estimate.png"), "--out", path("m.png")});
  setenv("HATCHLIGHT_IMAGE_CODECS_MODULE", built_path.c_str(), 1);
  EXPECT_EQ(error.rfind(path("photo.png") + ": --image: image codecs module " + missing +
                            ": not installed (reinstall hatchlight-renderer",
                        0),
            0u)
      << error;
  EXPECT_FALSE(fs::exists(path("m.png")));
}

}  // namespace
}  // namespace hatchlight::mr
