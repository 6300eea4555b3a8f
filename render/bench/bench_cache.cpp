#include "bench/bench_cache.h"

#include <cctype>
#include <filesystem>

#include "bench/technique_choice.h"
#include "image/image_files.h"

namespace hatchlight::bench {

std::string cache_file_path(const std::string& cache_dir, const BenchSource& source) {
  std::string scene = source.scene;  // a scene's name is free text: keep it one file name
  for (char& c : scene) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  }
  return cache_dir + "/bench-" + scene + "-" + content_hash(source.renderer) + ".json";
}

CachedTable load_cached_table(const std::string& cache_dir, const BenchSource& wanted) {
  const std::string path = cache_file_path(cache_dir, wanted);
  const std::optional<std::string> text = image::read_whole_file(path);
  if (!text) return {std::nullopt, path + ": not measured yet"};
  try {
    BenchTable table = decode_json(*text, path);
    if (std::string stale = stale_reason(table.source, wanted); !stale.empty()) {
      return {std::nullopt, path + ": stale: " + stale};
    }
    return {std::move(table), ""};
  } catch (const std::exception& error) {
    return {std::nullopt, error.what()};
  }
}

void store_cached_table(const std::string& cache_dir, const BenchTable& table) {
  std::filesystem::create_directories(cache_dir);
  image::write_file_atomically(cache_file_path(cache_dir, table.source), encode_json(table));
}

}  // namespace hatchlight::bench
