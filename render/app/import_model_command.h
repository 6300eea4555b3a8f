#pragma once
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// `hatchlight import-model --file F --out CACHEFILE --hash H ...`: hidden, internal. The child
// process that imports one model file for the parent (scene/model_import_child.h), so that a
// file which crashes or hangs the import library ends this process and not the kiosk.
void add_import_model_command(CLI::App& app);

}  // namespace hatchlight::app
