#include "mr/mr_detect_command.h"

#include <filesystem>
#include <iostream>
#include <span>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "image/image_files.h"

namespace hatchlight::mr {

namespace {

struct MrDetectOptions {
  std::string image;
  std::string estimate;
  std::string out;
  std::string scale_out;
  DetectionParams params;
};

// Reads an image, or says which file could not be read and why.
cv::Mat read_image(const std::string& path, int flags, const char* what) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": " + what + ": no such file");
  cv::Mat image;
  try {
    image = cv::imread(path, flags);
  } catch (const cv::Exception& error) {
    throw std::runtime_error(path + ": " + what + ": " + error.what());
  }
  if (image.empty())
    throw std::runtime_error(path + ": " + what + ": not a readable image (empty or corrupt)");
  return image;
}

void write_bytes(const std::string& path, std::span<const std::uint8_t> bytes) {
  image::write_file_atomically(path, bytes);
}

void run(const MrDetectOptions& options) {
  const cv::Mat photo = read_image(options.image, cv::IMREAD_COLOR, "--image");
  const cv::Mat estimate = read_image(options.estimate, cv::IMREAD_GRAYSCALE, "--estimate");
  if (estimate.size() != photo.size()) {
    throw std::runtime_error(options.estimate + ": --estimate is " + std::to_string(estimate.cols) +
                             "x" + std::to_string(estimate.rows) + " but " + options.image +
                             " is " + std::to_string(photo.cols) + "x" +
                             std::to_string(photo.rows));
  }
  const ShadowDetection detection = detect_shadow(photo, estimate, options.params);
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", detection.mask, png))
    throw std::runtime_error(options.out + ": cannot encode PNG");
  write_bytes(options.out, png);
  std::cout << options.out << "\n";
  if (!options.scale_out.empty()) {
    const std::string json = encode_scale_json(detection);
    write_bytes(options.scale_out,
                std::span(reinterpret_cast<const std::uint8_t*>(json.data()), json.size()));
    std::cout << options.scale_out << "\n";
  }
}

}  // namespace

std::string encode_scale_json(const ShadowDetection& detection) {
  nlohmann::json json;
  json["rho"] = {
      {"r", detection.rho_bgr[2]}, {"g", detection.rho_bgr[1]}, {"b", detection.rho_bgr[0]}};
  json["shadow_px"] = detection.shadow_px;
  json["lit_px"] = detection.lit_px;
  return json.dump(2) + "\n";
}

void add_mr_detect_command(CLI::App& app) {
  auto options = std::make_shared<MrDetectOptions>();
  CLI::App* command = app.add_subcommand(
      "mr-detect",
      "refine an estimated real-shadow mask on a photo: detected mask (+ per-channel scale ρ)");
  command
      ->add_option("--image", options->image, "the photo (any format OpenCV reads: jpg, png, ...)")
      ->required();
  command
      ->add_option("--estimate", options->estimate,
                   "8-bit mask of where shadows are expected (white = shadow)")
      ->required();
  command
      ->add_option("--out", options->out,
                   "detected mask, 8-bit PNG (white = shadow, grey = soft border)")
      ->required();
  command->add_option("--scale-out", options->scale_out,
                      "write ρ = mean(shadow)/mean(lit) per channel as JSON");
  command
      ->add_option("--band", options->params.band_px,
                   "search band half-width around the estimate, px")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  command->add_option("--soft-border", options->params.soft_border_px, "soft border half-width, px")
      ->capture_default_str()
      ->check(CLI::Range(0, 64));
  command->callback([options] { run(*options); });
}

}  // namespace hatchlight::mr
