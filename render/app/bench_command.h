#pragma once
#include <CLI/CLI.hpp>

namespace hatchlight::app {

// `hatchlight bench`: every technique and its main parameters, time per frame against error
// from the exact reference (bench.csv, bench.json, bench.md, pareto.svg).
void add_bench_command(CLI::App& app);

}  // namespace hatchlight::app
