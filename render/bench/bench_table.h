#pragma once
// The bench's results: one row per technique setting, its time per frame and its error
// against the reference, and the encodings `hatchlight bench` writes (bench.json, bench.csv,
// bench.md). bench.json is also the cache `technique=auto` chooses from. Pure.
#include <string>
#include <vector>

#include "bench/bench_sweep.h"
#include "bench/visibility_error.h"

namespace hatchlight::bench {

// Raised whenever bench.json's layout changes: a cache of another version is stale.
inline constexpr int kBenchFormatVersion = 1;

struct BenchRow {
  BenchCase bench_case;
  double median_ms = 0.0;
  double p95_ms = 0.0;
  int frames = 0;               // timed frames behind the median
  std::string timer = "wall";   // "gpu" (timer queries) or "wall" (glFinish each frame)
  double wall_median_ms = 0.0;  // wall time with glFinish, also where the GPU's is the median
  std::string shown;            // the technique that drew (a fallback when it is unavailable)
  VisibilityError error;
  bool pareto = false;  // on its light's Pareto front of (median_ms, headline error)
};

// What a row's error is plotted and chosen by: % of pixels off by more than 0.5 under the
// hard light, mean absolute error under the soft one.
double headline_error(const BenchRow& row);
const char* headline_error_name(LightKind light);

// Who measured, what and where: the cache key of technique=auto.
struct BenchSource {
  std::string scene;       // name
  std::string scene_hash;  // content_hash of the scene file
  std::string renderer;    // "GL_RENDERER | GL_VERSION"
  int width_px = 0;
  int height_px = 0;
  float soft_radius_m = 0.0f;  // the soft light's radius
  int reference_strata = 0;    // soft reference: N×N rays per pixel
  std::string measured_utc;    // ISO 8601
};

struct BenchTable {
  int format_version = kBenchFormatVersion;
  BenchSource source;
  std::vector<BenchRow> rows;
};

// Marks each row on its light's Pareto front.
void mark_pareto_fronts(std::vector<BenchRow>& rows);

// FNV-1a 64 of the bytes, as 16 hex digits: stable across builds and machines.
std::string content_hash(const std::string& bytes);

std::string encode_json(const BenchTable& table);
// Throws std::runtime_error "ORIGIN: FIELD: message" when the text is not a bench table of
// this format version.
BenchTable decode_json(const std::string& text, const std::string& origin);
std::string encode_csv(const BenchTable& table);
std::string encode_markdown(const BenchTable& table);

}  // namespace hatchlight::bench
