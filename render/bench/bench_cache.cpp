#include "bench/bench_cache.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>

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
  std::ifstream in(path, std::ios::binary);
  if (!in) return {std::nullopt, path + ": not measured yet"};
  std::stringstream text;
  text << in.rdbuf();
  try {
    BenchTable table = decode_json(text.str(), path);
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
  const std::string json = encode_json(table);
  image::write_file_atomically(
      cache_file_path(cache_dir, table.source),
      std::span(reinterpret_cast<const uint8_t*>(json.data()), json.size()));
}

}  // namespace hatchlight::bench
