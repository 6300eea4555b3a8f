#pragma once
// technique=auto: the most accurate technique setting whose measured frame time fits the
// budget, from a bench table measured on this device for this scene. Pure.
#include <optional>
#include <string>
#include <vector>

#include "bench/bench_table.h"

namespace hatchlight::bench {

struct TechniqueChoice {
  BenchCase bench_case;  // technique and the settings it was measured with
  double median_ms = 0.0;
  double error = 0.0;        // headline_error of its row
  bool fits_budget = false;  // false: nothing fitted, this is the fastest
};

// Among `light`'s rows that drew what they asked for with finite output: the lowest headline
// error with median_ms ≤ frame_budget_ms (ties: the faster); when none fits, the fastest.
// nullopt when the table has no usable row for that light.
std::optional<TechniqueChoice> choose_technique(const std::vector<BenchRow>& rows, LightKind light,
                                                double frame_budget_ms);

// Why `cached` cannot stand for `wanted` (the scene file changed, another device or
// resolution); empty when it can. The format version is checked when the file is read.
std::string stale_reason(const BenchSource& cached, const BenchSource& wanted);

}  // namespace hatchlight::bench
