#include <gtest/gtest.h>

#include <set>
#include <string>

#include "bench/bench_sweep.h"

namespace hatchlight::bench {
namespace {

const std::set<std::string> kTechniques = {"planar", "volume", "map", "pcf", "pcss", "area"};

TEST(BenchSweep, EveryTechniqueUnderBothLights) {
  for (SweepSize size : {SweepSize::Full, SweepSize::Quick}) {
    std::set<std::string> hard, soft;
    for (const BenchCase& c : bench_sweep(size))
      (c.light == LightKind::Hard ? hard : soft).insert(c.technique);
    EXPECT_EQ(hard, kTechniques);
    EXPECT_EQ(soft, kTechniques);
  }
}

TEST(BenchSweep, QuickIsASubsetOfFullAndNoCaseTwice) {
  std::set<std::string> full;
  for (const BenchCase& c : bench_sweep(SweepSize::Full)) {
    EXPECT_TRUE(full.insert(light_kind_name(c.light) + (" " + case_label(c))).second)
        << case_label(c);
  }
  const std::vector<BenchCase> quick = bench_sweep(SweepSize::Quick);
  EXPECT_LT(quick.size(), full.size());
  for (const BenchCase& c : quick) {
    EXPECT_TRUE(full.contains(light_kind_name(c.light) + (" " + case_label(c)))) << case_label(c);
  }
}

TEST(BenchSweep, MapSizesSpan256To4096) {
  std::set<std::string> sizes;
  for (const BenchCase& c : bench_sweep(SweepSize::Full)) {
    for (const std::string& s : c.settings) {
      if (c.technique == "map" && s.starts_with("shadow.map_size=")) sizes.insert(s);
    }
  }
  EXPECT_TRUE(sizes.contains("shadow.map_size=256"));
  EXPECT_TRUE(sizes.contains("shadow.map_size=4096"));
}

}  // namespace
}  // namespace hatchlight::bench
