#include "bench/technique_choice.h"

#include <cmath>

#include <spdlog/fmt/fmt.h>

namespace hatchlight::bench {

std::optional<TechniqueChoice> choose_technique(const std::vector<BenchRow>& rows, LightKind light,
                                                double frame_budget_ms) {
  const BenchRow* best = nullptr;
  const BenchRow* fastest = nullptr;
  for (const BenchRow& row : rows) {
    const bool usable = row.bench_case.light == light && row.shown == row.bench_case.technique &&
                        row.error.non_finite_px == 0 && row.error.compared_px > 0 &&
                        std::isfinite(row.median_ms);
    if (!usable) continue;
    if (fastest == nullptr || row.median_ms < fastest->median_ms) fastest = &row;
    if (row.median_ms > frame_budget_ms) continue;
    const double error = headline_error(row);
    if (best == nullptr || error < headline_error(*best) ||
        (error == headline_error(*best) && row.median_ms < best->median_ms)) {
      best = &row;
    }
  }
  const BenchRow* chosen = best != nullptr ? best : fastest;
  if (chosen == nullptr) return std::nullopt;
  return TechniqueChoice{chosen->bench_case, chosen->median_ms, headline_error(*chosen),
                         best != nullptr};
}

std::string stale_reason(const BenchSource& cached, const BenchSource& wanted) {
  if (cached.scene_hash != wanted.scene_hash) {
    return fmt::format("scene '{}' changed since it was measured", wanted.scene);
  }
  if (cached.renderer != wanted.renderer) {
    return fmt::format("measured on '{}', this is '{}'", cached.renderer, wanted.renderer);
  }
  if (cached.width_px != wanted.width_px || cached.height_px != wanted.height_px) {
    return fmt::format("measured at {}x{}, this screen is {}x{}", cached.width_px, cached.height_px,
                       wanted.width_px, wanted.height_px);
  }
  return "";
}

}  // namespace hatchlight::bench
