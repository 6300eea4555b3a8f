#pragma once
// Shared by the headless render tests: open the default exhibit on llvmpipe and geometry
// helpers that predict, on the CPU, where things must appear on screen.
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "kiosk/exhibit.h"
#include "scene/scene.h"

namespace hatchlight::testing {

// A 2D mask, rows bottom to top like GL read-backs.
struct Mask {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> bits;
  bool at(int x, int y) const { return bits[size_t(y) * size_t(width) + size_t(x)] != 0; }
  size_t count() const;
  // Pixels whose whole (2r+1)^2 neighbourhood is set / any of it is set.
  Mask eroded(int radius) const;
  Mask dilated(int radius) const;
};

// Fills every triangle whose corners are in window coordinates (x right, y up, pixels).
void rasterise_triangle(Mask& mask, const glm::vec2& a, const glm::vec2& b, const glm::vec2& c);

// Window coordinates of a world point through view_projection, or false behind the camera.
bool to_window(const glm::mat4& view_projection, const glm::vec3& point, int width, int height,
               glm::vec2& out);

app::Exhibit open_test_exhibit(const std::string& scene, int width, int height,
                               const std::vector<std::string>& set = {});

// A test's own temporary folder (its scenes) with the model cache in it (HATCHLIGHT_CACHE_DIR),
// so tests never share ~/.cache or each other's cache files; both gone with it.
class ScratchModelCache {
 public:
  explicit ScratchModelCache(const std::string& name);
  ~ScratchModelCache();
  ScratchModelCache(const ScratchModelCache&) = delete;
  ScratchModelCache& operator=(const ScratchModelCache&) = delete;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
};

// Writes `text` to a fresh .toml in the temp folder; returns its path.
std::string write_temp_scene(const std::string& text);

// The whole text of a file (a scene to vary).
std::string read_text_file(const std::string& path);

}  // namespace hatchlight::testing
