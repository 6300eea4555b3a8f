#include "kiosk/auto_technique.h"

#include <spdlog/spdlog.h>

#include "kiosk/exhibit.h"
#include "bench/bench_cache.h"
#include "bench/technique_choice.h"
#include "control/assignment.h"
#include "image/image_files.h"

namespace hatchlight::app {
namespace {

// The chosen case as control values; empty (pcf) when the table has no row for the light.
control::Update chosen_update(const bench::BenchTable& table, bench::LightKind light,
                              double frame_budget_ms) {
  const std::optional<bench::TechniqueChoice> choice =
      bench::choose_technique(table.rows, light, frame_budget_ms);
  if (!choice) {
    spdlog::warn("technique=auto: no usable {}-light row in the bench table; showing pcf",
                 bench::light_kind_name(light));
    return {};
  }
  control::Update update = {{"technique", choice->bench_case.technique}};
  for (const std::string& token : choice->bench_case.settings) {
    control::Result<control::Assignment> assignment = control::parse_assignment(token);
    if (!assignment) {
      spdlog::warn("technique=auto: bench table setting '{}': {}; showing pcf", token,
                   assignment.error().message);
      return {};
    }
    if (assignment.value().key != "light.radius") update.push_back(assignment.value());
  }
  spdlog::info("technique=auto, {} light: {} ({:.1f} ms, error {:.4g}{})",
               bench::light_kind_name(light), bench::case_label(choice->bench_case),
               choice->median_ms, choice->error,
               choice->fits_budget
                   ? ""
                   : fmt::format("; nothing fits {} ms, this is the fastest", frame_budget_ms));
  return update;
}

}  // namespace

bench::BenchSource bench_source_of(const frame::Renderer& renderer) {
  bench::BenchSource source;
  source.scene = renderer.scene().name;
  // A scene file gone since it loaded hashes as empty: stale against any table.
  source.scene_hash =
      bench::content_hash(image::read_whole_file(renderer.scene().source_path).value_or(""));
  source.renderer = gl_device_name();
  source.width_px = renderer.width_px();
  source.height_px = renderer.height_px();
  return source;
}

void choose_auto_technique(frame::Renderer& renderer, const AutoTechniqueSettings& settings) {
  const bench::CachedTable cached =
      bench::load_cached_table(settings.cache_dir, bench_source_of(renderer));
  if (!cached.table) {
    spdlog::info("technique=auto: {}; it shows pcf until `hatchlight bench --cache-dir {}` has run",
                 cached.why_not, settings.cache_dir);
    renderer.set_auto_choice({});
    return;
  }
  renderer.set_auto_choice(
      {chosen_update(*cached.table, bench::LightKind::Hard, settings.frame_budget_ms),
       chosen_update(*cached.table, bench::LightKind::Soft, settings.frame_budget_ms)});
}

}  // namespace hatchlight::app
