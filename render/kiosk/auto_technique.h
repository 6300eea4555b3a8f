#pragma once
// technique=auto for a running renderer: the bench table measured for its scene on this
// device (bench/bench_cache.h), chosen from for the frame budget. Reads one small file; never
// measures (a table is made by `hatchlight bench --cache-dir`, which the kiosk's
// hatchlight-bench.service runs beside it when the table is missing or stale).
#include <string>

#include "kiosk/auto_technique_settings.h"
#include "bench/bench_table.h"
#include "frame/renderer.h"

namespace hatchlight::app {

// The renderer's scene and device, as the cache knows them.
bench::BenchSource bench_source_of(const frame::Renderer& renderer);

// Looks the table up and sets the renderer's choice for both lights; with no fresh table the
// renderer shows pcf. Says in the log what was chosen, or why there is nothing to choose from.
void choose_auto_technique(frame::Renderer& renderer, const AutoTechniqueSettings& settings);

}  // namespace hatchlight::app
