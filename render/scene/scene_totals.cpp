#include "scene/scene_totals.h"

#include <spdlog/fmt/fmt.h>

namespace hatchlight::scene {

std::string count_text(std::uint64_t count) {
  const std::string digits = std::to_string(count);
  std::string grouped;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) grouped += ' ';
    grouped += digits[i];
  }
  return grouped;
}

std::optional<std::string> SceneTotals::add(std::string_view object, const MeshSize& size) {
  MeshSize total = total_;
  total += size;
  auto over = [&](std::uint64_t scene, std::uint64_t cap, std::uint64_t own,
                  std::string_view what) {
    return fmt::format("the scene would have {} {}; at most {} across all objects ({}: {})",
                       count_text(scene), what, count_text(cap), object, count_text(own));
  };
  if (total.triangles > kMaxSceneTriangles) {
    return over(total.triangles, kMaxSceneTriangles, size.triangles, "triangles");
  }
  if (total.vertices > kMaxSceneVertices) {
    return over(total.vertices, kMaxSceneVertices, size.vertices, "vertices");
  }
  if (total.bytes() > kMaxSceneMeshBytes) {
    return fmt::format(
        "the scene would have {} bytes of mesh data; at most {} ({} MiB) across all objects ({}: "
        "{})",
        count_text(total.bytes()), count_text(kMaxSceneMeshBytes), kMaxSceneMeshBytes >> 20, object,
        count_text(size.bytes()));
  }
  total_ = total;
  return std::nullopt;
}

std::optional<std::string> SceneTotals::add_loaded_model(std::string_view object,
                                                         std::uint64_t triangles) {
  if (loaded_model_triangles_ + triangles > kMaxSceneLoadedModelTriangles) {
    return fmt::format(
        "the scene's model files would have {} triangles; at most {} before they are simplified "
        "({}: {})",
        count_text(loaded_model_triangles_ + triangles), count_text(kMaxSceneLoadedModelTriangles),
        object, count_text(triangles));
  }
  loaded_model_triangles_ += triangles;
  return std::nullopt;
}

}  // namespace hatchlight::scene
