#pragma once
// What a whole scene may hold: its meshes' vertices, triangles and bytes summed over all
// objects, checked while the scene file is read, before each object's mesh is made, so a
// scene too big for the kiosk is refused with the numbers instead of running out of memory.
//
// Sized for a Raspberry Pi 4 kiosk (2 GB, V3D GPU sharing that memory). Measured on llvmpipe:
// the kiosk holds about 225-260 B per triangle of a UV sphere with every technique warmed up
// (the mesh on the CPU and the GPU, the volume technique's welded edges), 28 B of it mesh
// data; during a reload the shown scene and the new one are held at once. The default
// exhibit has 9 632 triangles.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "scene/mesh.h"

namespace hatchlight::scene {

// 2^20: ~260 MB held per scene, twice that during a reload, within a 2 GB kiosk; and every
// pass of a frame (G-buffer, six cube faces of a point light's map) draws them all, which
// keeps a moved light at a few frames a second on a Pi-class GPU. Past it the scene is refused.
inline constexpr std::uint64_t kMaxSceneTriangles = std::uint64_t(1) << 20;
// 2^20: the largest single shapes (a 1024 × 512 sphere or trefoil) have half of this; inline
// triangles have three vertices each. Past it the scene is refused.
inline constexpr std::uint64_t kMaxSceneVertices = std::uint64_t(1) << 20;
// 32 MiB of vertices and indices (the CPU copy; the GPU holds another): holds the largest
// single shape (28 MiB) and bounds a scene of many vertex-heavy objects below what the two
// counts allow together (44 MiB). Past it the scene is refused.
inline constexpr std::uint64_t kMaxSceneMeshBytes = std::uint64_t(32) << 20;

// 2^22 (the import's own cap on one file): what model files bring before they are fitted to the
// view (model_detail.h), which is held until then; the caps above apply to what is drawn.
// Without a simplifier (meshoptimizer) models count as drawn, against the caps above.
inline constexpr std::uint64_t kMaxSceneLoadedModelTriangles = std::uint64_t(1) << 22;

// "1 048 576": a count for a message, exact (near a cap, rounded figures would read equal).
std::string count_text(std::uint64_t count);

class SceneTotals {
 public:
  // Adds an object's mesh (`object`: "object[3] sphere"). When the scene would pass a cap,
  // nothing is added and the message gives the scene's count, the cap and this object's part:
  // "the scene would have 1 572 864 triangles; at most 1 048 576 across all objects (object[3]
  // sphere: 1 048 576)".
  std::optional<std::string> add(std::string_view object, const MeshSize& size);
  // A model file's mesh, to be fitted to the view: against kMaxSceneLoadedModelTriangles.
  std::optional<std::string> add_loaded_model(std::string_view object, std::uint64_t triangles);
  const MeshSize& total() const { return total_; }

 private:
  MeshSize total_;
  std::uint64_t loaded_model_triangles_ = 0;
};

}  // namespace hatchlight::scene
