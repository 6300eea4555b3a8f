// Model files through the whole import path (assimp, the PLY size check, repair, normals, hatch
// coordinates): an error message or a mesh whose indices are in range; never a crash. The input's
// first line names the format ("obj", "ply", "stl", "gltf", "glb"); the rest is the file, written
// to a temporary file of that extension because the import takes a path, as scenes give it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <string_view>
#include <unistd.h>

#include "scene/mesh_normals.h"
#include "scene/mesh_repair.h"
#include "scene/model_hatch_coordinates.h"
#include "scene/model_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 65536) return 0;
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t newline = input.find('\n');
  if (newline == std::string_view::npos) return 0;
  const std::string_view extension = input.substr(0, newline);
  if (extension != "obj" && extension != "ply" && extension != "stl" && extension != "gltf" &&
      extension != "glb") {
    return 0;
  }
  const std::string path =
      "/tmp/hatchlight-fuzz-model-" + std::to_string(getpid()) + "." + std::string(extension);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(input.data() + newline + 1, std::streamsize(size - newline - 1));
  }
  hatchlight::scene::ModelLimits limits;
  limits.max_file_bytes = 1 << 20;
  limits.max_triangles = 1 << 16;
  limits.max_bytes = 16 << 20;
  auto model = hatchlight::scene::import_model_file(path, limits);
  std::remove(path.c_str());
  if (!model.ok()) return 0;
  auto repaired = hatchlight::scene::repair_mesh(model.value());
  if (!repaired.ok()) return 0;
  hatchlight::scene::Mesh mesh =
      hatchlight::scene::smooth_normals(repaired.value().positions, repaired.value().indices,
                                        hatchlight::scene::kDefaultCreaseAngleDeg);
  hatchlight::scene::assign_hatch_coordinates(mesh, 2.0f);
  for (std::uint32_t index : mesh.indices) {
    if (index >= mesh.vertices.size()) std::abort();
  }
  return 0;
}
