// Scene files (TOML, procedural meshes with their parameters): load or throw a SceneError /
// std::runtime_error with a message; never crash. The file goes through a temporary file
// because load_scene_file takes a path, as the renderer does.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Meshes are generated from the file's parameters; keep inputs small so a huge mesh
  // request is the loader's to refuse rather than the fuzzer's time to spend.
  if (size > 4096) return 0;
  static const std::string path =
      "/tmp/hatchlight-fuzz-scene-" + std::to_string(getpid()) + ".toml";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    hatchlight::scene::Scene scene = hatchlight::scene::load_scene_file(path);
    for (const auto& object : scene.objects) {
      for (std::uint32_t index : object.mesh.indices) {
        if (index >= object.mesh.vertices.size()) std::abort();
      }
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
