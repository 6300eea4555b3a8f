#pragma once
// pareto.svg: error against time per frame, one panel per light (their errors are different
// measures), one colour per technique, the Pareto front joined and its points ringed. Pure:
// SVG is a small text format, written by hand.
#include <string>

#include "bench/bench_table.h"

namespace hatchlight::bench {

std::string encode_pareto_svg(const BenchTable& table);

}  // namespace hatchlight::bench
