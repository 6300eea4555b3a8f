#include "render_test_support.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include <unistd.h>

#include "image/image_files.h"

namespace hatchlight::testing {

size_t Mask::count() const { return size_t(std::count(bits.begin(), bits.end(), 1)); }

namespace {

Mask morphology(const Mask& in, int radius, bool erode) {
  Mask out = in;
  for (int y = 0; y < in.height; ++y) {
    for (int x = 0; x < in.width; ++x) {
      bool all = true, any = false;
      for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
          int sx = std::clamp(x + dx, 0, in.width - 1), sy = std::clamp(y + dy, 0, in.height - 1);
          bool set = in.at(sx, sy);
          all = all && set;
          any = any || set;
        }
      }
      out.bits[size_t(y) * size_t(in.width) + size_t(x)] = (erode ? all : any) ? 1 : 0;
    }
  }
  return out;
}

float edge(const glm::vec2& a, const glm::vec2& b, const glm::vec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

}  // namespace

Mask Mask::eroded(int radius) const { return morphology(*this, radius, true); }
Mask Mask::dilated(int radius) const { return morphology(*this, radius, false); }

void rasterise_triangle(Mask& mask, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c) {
  float area = edge(a, b, c);
  if (std::abs(area) < 1e-9f) return;
  int x0 = std::max(0, int(std::floor(std::min({a.x, b.x, c.x}))));
  int x1 = std::min(mask.width - 1, int(std::ceil(std::max({a.x, b.x, c.x}))));
  int y0 = std::max(0, int(std::floor(std::min({a.y, b.y, c.y}))));
  int y1 = std::min(mask.height - 1, int(std::ceil(std::max({a.y, b.y, c.y}))));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
      float w0 = edge(b, c, p) / area, w1 = edge(c, a, p) / area, w2 = edge(a, b, p) / area;
      if (w0 >= 0 && w1 >= 0 && w2 >= 0) mask.bits[size_t(y) * size_t(mask.width) + size_t(x)] = 1;
    }
  }
}

bool to_window(const glm::mat4& view_projection, const glm::vec3& point, int width, int height,
               glm::vec2& out) {
  glm::vec4 clip = view_projection * glm::vec4(point, 1.0f);
  if (clip.w <= 1e-6f) return false;
  glm::vec2 ndc = glm::vec2(clip) / clip.w;
  out = (ndc * 0.5f + 0.5f) * glm::vec2(float(width), float(height));
  return true;
}

app::Exhibit open_test_exhibit(const std::string& scene, int width, int height,
                               const std::vector<std::string>& set) {
  app::ExhibitOptions options;
  options.scene = scene;
  options.set = set;
  options.platform = platform::PlatformKind::Surfaceless;
  options.display.offscreen = {width, height};
  return app::open_exhibit(options);
}

ScratchModelCache::ScratchModelCache(const std::string& name)
    : folder_(std::filesystem::temp_directory_path() /
              ("hatchlight-" + name + "-" + std::to_string(::getpid()))) {
  std::filesystem::create_directories(folder_);
  ::setenv("HATCHLIGHT_CACHE_DIR", (folder_ / "cache").c_str(), 1);
}

ScratchModelCache::~ScratchModelCache() {
  ::unsetenv("HATCHLIGHT_CACHE_DIR");
  std::error_code error;
  std::filesystem::remove_all(folder_, error);
}

std::string write_temp_scene(const std::string& text) {
  static int counter = 0;
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("hatchlight_test_scene_" + std::to_string(getpid()) + "_" +
                             std::to_string(counter++) + ".toml"))
                               .string();
  std::ofstream(path) << text;
  return path;
}

std::string read_text_file(const std::string& path) {
  return image::read_whole_file(path).value_or("");
}

}  // namespace hatchlight::testing
