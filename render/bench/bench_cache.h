#pragma once
// Where technique=auto keeps bench tables: one file per scene and device in a cache folder
// (the kiosk's /var/cache/hatchlight), bench.json's format. A table is used only when its
// format version, scene content, device and resolution match (technique_choice.h).
#include <optional>
#include <string>

#include "bench/bench_table.h"

namespace hatchlight::bench {

// CACHE_DIR/bench-SCENE-HASH.json, HASH the content hash of the renderer string: a board and
// a GPU server sharing a cache folder do not overwrite each other.
std::string cache_file_path(const std::string& cache_dir, const BenchSource& source);

struct CachedTable {
  std::optional<BenchTable> table;  // set when fresh
  std::string why_not;              // otherwise: missing, unreadable, stale (and why)
};
CachedTable load_cached_table(const std::string& cache_dir, const BenchSource& wanted);

// Writes atomically (a kiosk reading it never sees half a file); creates the folder.
void store_cached_table(const std::string& cache_dir, const BenchTable& table);

}  // namespace hatchlight::bench
