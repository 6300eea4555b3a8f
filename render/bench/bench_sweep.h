#pragma once
// What `hatchlight bench` measures: every technique, under a hard light (a point: the
// techniques' hard error) and a soft one (the light's disc: their soft error), over their
// main parameters. Pure.
#include <string>
#include <vector>

namespace hatchlight::bench {

enum class LightKind { Hard, Soft };
const char* light_kind_name(LightKind kind);  // "hard", "soft"

struct BenchCase {
  std::string technique;
  LightKind light = LightKind::Hard;
  std::vector<std::string> settings;  // control K=V tokens beyond technique and light
};

enum class SweepSize { Full, Quick };

// Every technique appears under both lights: a hard technique under the soft light shows what
// its sharp edge costs against the true penumbra; the soft ones' parameters are swept there.
std::vector<BenchCase> bench_sweep(SweepSize size);

// "shadow.map_size=1024 pcf.taps=8": one case's settings, space-separated.
std::string settings_text(const BenchCase& bench_case);
// "technique shadow.map_size=1024 pcf.taps=8": one case's row label.
std::string case_label(const BenchCase& bench_case);

}  // namespace hatchlight::bench
