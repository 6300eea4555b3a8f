#pragma once
// The model import in a child process (issue 14): assimp has crashed, hung and aborted on files
// a museum might bring, and the kiosk imports on its scene-load thread. So the program spawns
// itself (`hatchlight import-model`, util/child_process.h) to import, repair and write the
// prepared model in the cache format (model_cache.h) to the cache file, or to a private
// temporary folder when the cache is off; the parent reads and checks that file as it reads a
// cache hit. A child that crashes, hangs, runs out of memory or writes garbage is a named error
// ("the importer crashed (signal 11)"), and the caller keeps running.
//
// Which path a caller takes: load_prepared_model (model_loading.h) isolates when
// ModelLoadOptions::isolation is set, which it is by default once set_model_import_isolation()
// was called: hatchlight's main() does, so run, render, prepare, reference, export and bench
// all import in a child. Unit tests and fuzz targets that link hl_scene without the program
// import in-process.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "control/util/child_process.h"
#include "control/util/result.h"
#include "scene/model_cache.h"
#include "scene/model_import.h"

namespace hatchlight::scene {

struct ModelImportIsolation {
  std::string executable;  // hatchlight itself: "/proc/self/exe"
  util::ChildLimits limits;
};

// Limits sized to the model caps: the address space is at least 2 GiB and three times what the
// files and the imported arrays may be (assimp's copies, the repair's).
ModelImportIsolation isolation_for(const std::string& executable, const ModelLimits& limits);

// The default of every ModelLoadOptions from now on (thread-safe; set once, early in main()).
void set_model_import_isolation(std::optional<ModelImportIsolation> isolation);
std::optional<ModelImportIsolation> model_import_isolation();

// The child's command line (the hidden subcommand `import-model`, app/import_model_command.cpp).
std::vector<std::string> model_import_child_argv(const std::string& executable,
                                                 const std::string& model_path,
                                                 const std::string& out_file,
                                                 std::uint64_t model_hash,
                                                 const ModelLimits& limits);

// The parent: imports `model_path` (whose content hash is `model_hash`) in a child that writes
// to `cache_file`, or to a private temporary file when that is empty, and reads the result back.
// The error names no path.
control::Result<CachedModel, std::string> prepare_model_isolated(
    const std::string& model_path, const std::string& cache_file, std::uint64_t model_hash,
    const ModelLimits& limits, const ModelImportIsolation& isolation);

// The child: import, prepare and write `out_file` atomically; returns the exit status (0, 1
// with "import-model: MESSAGE" on stderr, or util::kChildOutOfMemoryStatus).
int run_model_import_child(const std::string& model_path, const std::string& out_file,
                           std::uint64_t model_hash, const ModelLimits& limits);

// What the child prints before its error message, for the parent to find it among log lines.
inline constexpr const char* kImportChildErrorPrefix = "import-model: ";

}  // namespace hatchlight::scene
