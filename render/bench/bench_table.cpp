#include "bench/bench_table.h"

#include <cstdint>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <spdlog/fmt/fmt.h>

#include "bench/pareto_front.h"

namespace hatchlight::bench {
namespace {

using nlohmann::json;

LightKind light_kind(const std::string& name, const std::string& origin) {
  if (name == "hard") return LightKind::Hard;
  if (name == "soft") return LightKind::Soft;
  throw std::runtime_error(origin + ": rows.light: expected \"hard\" or \"soft\", got \"" + name +
                           "\"");
}

}  // namespace

double headline_error(const BenchRow& row) {
  return row.bench_case.light == LightKind::Hard ? 100.0 * row.error.mismatch_fraction
                                                 : row.error.mean_abs_error;
}

const char* headline_error_name(LightKind light) {
  return light == LightKind::Hard ? "% px off by > 0.5" : "mean |error|";
}

void mark_pareto_fronts(std::vector<BenchRow>& rows) {
  for (LightKind light : {LightKind::Hard, LightKind::Soft}) {
    std::vector<CostPoint> points;
    std::vector<size_t> index;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].bench_case.light != light) continue;
      points.push_back({rows[i].median_ms, headline_error(rows[i])});
      index.push_back(i);
    }
    const std::vector<bool> front = pareto_front(points);
    for (size_t k = 0; k < index.size(); ++k) rows[index[k]].pareto = front[k];
  }
}

std::string content_hash(const std::string& bytes) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char byte : bytes) {
    hash ^= byte;
    hash *= 0x100000001b3ull;
  }
  return fmt::format("{:016x}", hash);
}

std::string encode_json(const BenchTable& table) {
  const BenchSource& s = table.source;
  json rows = json::array();
  for (const BenchRow& row : table.rows) {
    rows.push_back({{"technique", row.bench_case.technique},
                    {"light", light_kind_name(row.bench_case.light)},
                    {"settings", row.bench_case.settings},
                    {"shown", row.shown},
                    {"median_ms", row.median_ms},
                    {"p95_ms", row.p95_ms},
                    {"frames", row.frames},
                    {"timer", row.timer},
                    {"wall_median_ms", row.wall_median_ms},
                    {"compared_px", row.error.compared_px},
                    {"non_finite_px", row.error.non_finite_px},
                    {"mismatched_px", row.error.mismatched_px},
                    {"mismatch_percent", 100.0 * row.error.mismatch_fraction},
                    {"mean_abs_error", row.error.mean_abs_error},
                    {"p95_abs_error", row.error.p95_abs_error},
                    {"pareto", row.pareto}});
  }
  json root = {{"format_version", table.format_version},
               {"scene", s.scene},
               {"scene_hash", s.scene_hash},
               {"renderer", s.renderer},
               {"width", s.width_px},
               {"height", s.height_px},
               {"soft_radius_m", s.soft_radius_m},
               {"reference_strata", s.reference_strata},
               {"measured_utc", s.measured_utc},
               {"rows", rows}};
  return root.dump(2) + "\n";
}

BenchTable decode_json(const std::string& text, const std::string& origin) {
  json root = json::parse(text, nullptr, false);
  if (root.is_discarded() || !root.is_object()) throw std::runtime_error(origin + ": not JSON");
  std::string field;
  try {
    BenchTable table;
    field = "format_version";
    table.format_version = root.at(field).get<int>();
    if (table.format_version != kBenchFormatVersion) {
      throw std::runtime_error(fmt::format("{}: format_version: {} (this build writes {})", origin,
                                           table.format_version, kBenchFormatVersion));
    }
    BenchSource& s = table.source;
    field = "scene", s.scene = root.at(field).get<std::string>();
    field = "scene_hash", s.scene_hash = root.at(field).get<std::string>();
    field = "renderer", s.renderer = root.at(field).get<std::string>();
    field = "width", s.width_px = root.at(field).get<int>();
    field = "height", s.height_px = root.at(field).get<int>();
    field = "soft_radius_m", s.soft_radius_m = root.at(field).get<float>();
    field = "reference_strata", s.reference_strata = root.at(field).get<int>();
    field = "measured_utc", s.measured_utc = root.at(field).get<std::string>();
    field = "rows";
    for (const json& r : root.at(field)) {
      BenchRow row;
      field = "rows.technique", row.bench_case.technique = r.at("technique").get<std::string>();
      field = "rows.light",
      row.bench_case.light = light_kind(r.at("light").get<std::string>(), origin);
      field = "rows.settings",
      row.bench_case.settings = r.at("settings").get<std::vector<std::string>>();
      field = "rows.shown", row.shown = r.at("shown").get<std::string>();
      field = "rows.median_ms", row.median_ms = r.at("median_ms").get<double>();
      field = "rows.p95_ms", row.p95_ms = r.at("p95_ms").get<double>();
      field = "rows.frames", row.frames = r.at("frames").get<int>();
      field = "rows.timer", row.timer = r.at("timer").get<std::string>();
      field = "rows.wall_median_ms", row.wall_median_ms = r.at("wall_median_ms").get<double>();
      field = "rows.compared_px", row.error.compared_px = r.at("compared_px").get<size_t>();
      field = "rows.non_finite_px", row.error.non_finite_px = r.at("non_finite_px").get<size_t>();
      field = "rows.mismatched_px", row.error.mismatched_px = r.at("mismatched_px").get<size_t>();
      field = "rows.mismatch_percent";
      row.error.mismatch_fraction = r.at("mismatch_percent").get<double>() / 100.0;
      field = "rows.mean_abs_error",
      row.error.mean_abs_error = r.at("mean_abs_error").get<double>();
      field = "rows.p95_abs_error", row.error.p95_abs_error = r.at("p95_abs_error").get<double>();
      field = "rows.pareto", row.pareto = r.at("pareto").get<bool>();
      table.rows.push_back(std::move(row));
    }
    return table;
  } catch (const json::exception& error) {
    throw std::runtime_error(origin + ": " + field + ": " + error.what());
  }
}

std::string encode_csv(const BenchTable& table) {
  std::string out =
      "technique,light,settings,shown,median_ms,p95_ms,frames,timer,wall_median_ms,compared_px,"
      "non_finite_px,"
      "mismatch_percent,mean_abs_error,p95_abs_error,pareto\n";
  for (const BenchRow& r : table.rows) {
    // Settings are space-separated K=V tokens: no commas or quotes to escape.
    out += fmt::format("{},{},{},{},{:.3f},{:.3f},{},{},{:.3f},{},{},{:.4f},{:.5f},{:.5f},{}\n",
                       r.bench_case.technique, light_kind_name(r.bench_case.light),
                       settings_text(r.bench_case), r.shown, r.median_ms, r.p95_ms, r.frames,
                       r.timer, r.wall_median_ms, r.error.compared_px, r.error.non_finite_px,
                       100.0 * r.error.mismatch_fraction, r.error.mean_abs_error,
                       r.error.p95_abs_error, r.pareto ? 1 : 0);
  }
  return out;
}

std::string encode_markdown(const BenchTable& table) {
  const BenchSource& s = table.source;
  std::string out = fmt::format(
      "Scene `{}` at {}×{} on {}, {}. Hard light: a point; soft light: a disc of radius {} m "
      "(reference {}×{} rays per pixel). Median and p95 by {}; wall: with glFinish. ★ = on the "
      "Pareto front of its light.\n\n",
      s.scene, s.width_px, s.height_px, s.renderer, s.measured_utc, s.soft_radius_m,
      s.reference_strata, s.reference_strata,
      table.rows.empty() || table.rows.front().timer == "wall" ? "wall time" : "GPU timer queries");
  out +=
      "| light | technique | settings | median ms | p95 ms | wall ms | % px off > 0.5 | mean abs "
      "error | p95 abs error | |\n";
  out += "|---|---|---|---:|---:|---:|---:|---:|---:|---|\n";
  for (const BenchRow& r : table.rows) {
    const std::string technique = r.shown == r.bench_case.technique
                                      ? r.bench_case.technique
                                      : r.bench_case.technique + " (showed " + r.shown + ")";
    out +=
        fmt::format("| {} | {} | {} | {:.1f} | {:.1f} | {:.1f} | {:.2f} | {:.4f} | {:.3f} | {} |\n",
                    light_kind_name(r.bench_case.light), technique, settings_text(r.bench_case),
                    r.median_ms, r.p95_ms, r.wall_median_ms, 100.0 * r.error.mismatch_fraction,
                    r.error.mean_abs_error, r.error.p95_abs_error, r.pareto ? "★" : "");
  }
  return out;
}

}  // namespace hatchlight::bench
