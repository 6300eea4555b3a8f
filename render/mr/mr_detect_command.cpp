#include "mr/mr_detect_command.h"

#include <filesystem>
#include <iostream>
#include <span>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/image_codecs.h"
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

// Reads an image through the image codecs module (OpenCV imgcodecs, loaded now), or says which
// file could not be read and why (the module's absence included).
cv::Mat read_image(const std::string& path, image::ImageReadMode mode, const char* what) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": " + what + ": no such file");
  image::DecodedImage decoded;
  try {
    decoded = image::read_image_file(path, mode);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(path + ": " + what + ": " + error.what());
  }
  const hl_image_pixels& pixels = decoded.pixels;
  const int type = mode == image::ImageReadMode::Grey8 ? CV_8UC1 : CV_8UC3;
  if (pixels.bytes_per_channel != 1 || CV_MAT_CN(type) != pixels.channels)
    throw std::runtime_error(path + ": " + what + ": decoded with an unexpected pixel layout");
  // A copy of its own: the module's buffer is released when `decoded` goes.
  return cv::Mat(pixels.height_px, pixels.width_px, type, const_cast<std::uint8_t*>(pixels.data),
                 pixels.stride_bytes)
      .clone();
}

void write_bytes(const std::string& path, std::span<const std::uint8_t> bytes) {
  image::write_file_atomically(path, bytes);
}

void run(const MrDetectOptions& options) {
  const cv::Mat photo = read_image(options.image, image::ImageReadMode::Bgr8, "--image");
  const cv::Mat estimate = read_image(options.estimate, image::ImageReadMode::Grey8, "--estimate");
  if (estimate.size() != photo.size()) {
    throw std::runtime_error(options.estimate + ": --estimate is " + std::to_string(estimate.cols) +
                             "x" + std::to_string(estimate.rows) + " but " + options.image +
                             " is " + std::to_string(photo.cols) + "x" +
                             std::to_string(photo.rows));
  }
  const ShadowDetection detection = detect_shadow(photo, estimate, options.params);
  std::vector<std::uint8_t> png;
  try {
    png = image::encode_png_grey(detection.mask.data, detection.mask.step[0], detection.mask.cols,
                                 detection.mask.rows);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(options.out + ": cannot encode PNG: " + error.what());
  }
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
