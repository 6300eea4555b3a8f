#pragma once
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// `hatchlight prepare --scene S`: imports, repairs and caches every model of a scene ahead of
// time (scene/model_loading.h), so the kiosk's first showing reads the cache; prints what it did
// per model.
void add_prepare_command(CLI::App& app);

}  // namespace hatchlight::app
