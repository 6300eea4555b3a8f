#include "scene/environment_probe.h"

#include <algorithm>
#include <filesystem>
#include <span>
#include <vector>

#include "control/util/input_file.h"
#include "image/png_decode.h"
#include "image/radiance_hdr.h"
#include "scene/radiance_probe.h"

namespace hatchlight::scene {
namespace {

using util::Range;

// A 16-bit RGB PNG or an uncompressed .hdr at the biggest size allowed is about 200 MB.
constexpr std::size_t kMaxProbeFileBytes = 256'000'000;
constexpr Range<float> kIntensity{0.0f, kMaxEnvironmentIntensity};
constexpr Range<float> kRotateDeg{-360.0f, 360.0f};

bool has_extension(const std::string& path, std::string_view extension) {
  std::string found = std::filesystem::path(path).extension().string();
  std::transform(found.begin(), found.end(), found.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return found == extension;
}

void append_texels(const image::LinearRgbImage& image, std::vector<glm::vec3>& radiance) {
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3) {
    radiance.emplace_back(image.rgb[i], image.rgb[i + 1], image.rgb[i + 2]);
  }
}

std::string resolved(const std::string& written, const std::string& scene_path) {
  if (std::filesystem::path(written).is_absolute()) return written;
  return (std::filesystem::path(scene_path).parent_path() / written).string();
}

// What is wrong with one probe file; read_environment names the file, field and line.
struct ProbeFileError {
  std::string message;
};

// One image file, decoded to linear RGB. Throws ProbeFileError.
image::LinearRgbImage read_probe_image(const std::string& path) {
  const bool hdr = has_extension(path, ".hdr");
  if (!hdr && !has_extension(path, ".png")) {
    throw ProbeFileError{"expected a Radiance .hdr or a .png file"};
  }
  control::Result<std::string, util::SourceError> bytes =
      util::read_input_file(path, kMaxProbeFileBytes, "an environment probe");
  if (!bytes) throw ProbeFileError{bytes.error().message};
  const std::span<const uint8_t> data(reinterpret_cast<const uint8_t*>(bytes.value().data()),
                                      bytes.value().size());
  try {
    return hdr ? image::decode_radiance_hdr(path, data, kMaxProbeSidePx, kMaxProbeTexels)
               : image::decode_png_linear(data, kMaxProbeSidePx, kMaxProbeTexels);
  } catch (const image::ImageDecodeError& error) {
    throw ProbeFileError{error.what()};
  }
}

// Reads the equirectangular image or the six faces into `probe`. Throws ProbeFileError, with
// `at` and `path` set to the face at fault.
void read_probe(const toml::node& node, const std::string& scene_path, RadianceProbe& probe,
                const toml::node*& at, std::string& path) {
  if (const std::optional<std::string> written = node.value<std::string>()) {
    path = resolved(*written, scene_path);
    const image::LinearRgbImage image = read_probe_image(path);
    probe.layout = ProbeLayout::Equirect;
    probe.width = image.width;
    probe.height = image.height;
    append_texels(image, probe.radiance);
    return;
  }
  probe.layout = ProbeLayout::Cube;
  for (const toml::node& face : *node.as_array()) {
    at = &face;
    path = resolved(*face.value<std::string>(), scene_path);
    const image::LinearRgbImage image = read_probe_image(path);
    if (image.width != image.height) {
      throw ProbeFileError{"a cube face must be square (this one is " +
                           std::to_string(image.width) + " x " + std::to_string(image.height) +
                           " px)"};
    }
    if (probe.width != 0 && image.width != probe.width) {
      throw ProbeFileError{"every cube face must be the size of the first (" +
                           std::to_string(probe.width) + " px a side; this one is " +
                           std::to_string(image.width) + ")"};
    }
    probe.width = probe.height = image.width;
    append_texels(image, probe.radiance);
  }
}

}  // namespace

Environment read_environment(const util::TomlReader& fields, const std::string& scene_path) {
  Environment environment;
  fields.number("intensity", kIntensity, environment.intensity);
  fields.number("rotate_deg", kRotateDeg, environment.rotate_deg);
  fields.boolean("irradiance_only", environment.irradiance_only);
  const toml::node* probe_node = fields.node("probe");
  // Before any file is read: a misspelt field fails without decoding a large probe.
  fields.reject_unknown();
  const std::string expected = "expected a path or an array of six paths (+x, -x, +y, -y, +z, -z)";
  if (probe_node == nullptr) fields.fail(nullptr, "probe", "missing; " + expected);

  const toml::array* faces = probe_node->as_array();
  const bool six_paths =
      faces != nullptr && faces->size() == 6 &&
      std::all_of(faces->begin(), faces->end(), [](const toml::node& n) { return n.is_string(); });
  if (!probe_node->is_string() && !six_paths) fields.fail(probe_node, "probe", expected);
  RadianceProbe probe;
  const toml::node* at = probe_node;
  try {
    read_probe(*probe_node, scene_path, probe, at, environment.probe_path);
  } catch (const ProbeFileError& error) {
    fields.fail(at, "probe", environment.probe_path + ": " + error.message);
  }
  if (probe.layout == ProbeLayout::Cube)
    environment.probe_path = resolved(*faces->get(0)->value<std::string>(), scene_path);
  if (const std::string bad = find_bad_radiance(probe); !bad.empty()) {
    fields.fail(probe_node, "probe", environment.probe_path + ": " + bad);
  }
  environment.radiance_sh = project_onto_sh(probe, environment.rotate_deg);
  if (!environment.irradiance_only) {
    environment.backdrop_width_texels = kBackdropWidthTexels;
    environment.backdrop_height_texels = kBackdropHeightTexels;
    environment.backdrop_tone = backdrop_tone(probe, environment.rotate_deg, environment.intensity,
                                              kBackdropWidthTexels, kBackdropHeightTexels);
  }
  return environment;
}

}  // namespace hatchlight::scene
