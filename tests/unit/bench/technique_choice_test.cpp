#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bench/bench_cache.h"
#include "bench/technique_choice.h"

namespace hatchlight::bench {
namespace {

BenchRow row(const std::string& technique, LightKind light, double ms, double error_percent) {
  BenchRow r;
  r.bench_case = {technique, light, {}};
  r.shown = technique;
  r.median_ms = ms;
  r.error.compared_px = 100;
  r.error.mismatch_fraction = error_percent / 100.0;
  r.error.mean_abs_error = error_percent / 100.0;
  return r;
}

const std::vector<BenchRow> kRows = {
    row("planar", LightKind::Hard, 5, 3.0), row("map", LightKind::Hard, 12, 1.0),
    row("pcf", LightKind::Hard, 20, 0.5),   row("volume", LightKind::Hard, 35, 0.1),
    row("pcss", LightKind::Soft, 30, 2.0),  row("area", LightKind::Soft, 90, 0.3)};

TEST(TechniqueChoice, MostAccurateWithinTheBudget) {
  EXPECT_EQ(choose_technique(kRows, LightKind::Hard, 25.0)->bench_case.technique, "pcf");
  EXPECT_EQ(choose_technique(kRows, LightKind::Hard, 40.0)->bench_case.technique, "volume");
  EXPECT_EQ(choose_technique(kRows, LightKind::Hard, 12.0)->bench_case.technique, "map");
  EXPECT_EQ(choose_technique(kRows, LightKind::Soft, 100.0)->bench_case.technique, "area");
  EXPECT_TRUE(choose_technique(kRows, LightKind::Hard, 25.0)->fits_budget);
}

TEST(TechniqueChoice, NothingFitsTakesTheFastest) {
  const std::optional<TechniqueChoice> choice = choose_technique(kRows, LightKind::Soft, 10.0);
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->bench_case.technique, "pcss");
  EXPECT_FALSE(choice->fits_budget);
}

TEST(TechniqueChoice, TiesGoToTheFaster) {
  std::vector<BenchRow> rows = {row("volume", LightKind::Hard, 30, 0.0),
                                row("planar", LightKind::Hard, 6, 0.0)};
  EXPECT_EQ(choose_technique(rows, LightKind::Hard, 50.0)->bench_case.technique, "planar");
}

TEST(TechniqueChoice, SkipsFallbacksAndNonFiniteRows) {
  std::vector<BenchRow> rows = kRows;
  rows[3].shown = "map";            // volume was unavailable: its figures are map's
  rows[2].error.non_finite_px = 4;  // pcf wrote NaN
  EXPECT_EQ(choose_technique(rows, LightKind::Hard, 40.0)->bench_case.technique, "map");
  EXPECT_FALSE(choose_technique({}, LightKind::Hard, 40.0));
}

BenchSource source() {
  return {"trefoil", "aaaa", "llvmpipe | GLES 3.2", 1280, 720, 0.2f, 16, "t"};
}

TEST(BenchCache, StaleWhenSceneDeviceOrResolutionDiffers) {
  EXPECT_EQ(stale_reason(source(), source()), "");
  BenchSource other = source();
  other.scene_hash = "bbbb";
  EXPECT_NE(stale_reason(source(), other).find("changed"), std::string::npos);
  other = source();
  other.renderer = "V3D 7.1 | OpenGL ES 3.1 Mesa";
  EXPECT_NE(stale_reason(source(), other).find("V3D"), std::string::npos);
  other = source();
  other.width_px = 1920;
  EXPECT_NE(stale_reason(source(), other), "");
}

TEST(BenchCache, StoresAndLoadsPerSceneAndDevice) {
  const std::string dir = ::testing::TempDir() + "/bench_cache_test";
  std::filesystem::remove_all(dir);
  EXPECT_NE(load_cached_table(dir, source()).why_not.find("not measured yet"), std::string::npos);
  BenchTable table;
  table.source = source();
  table.rows = kRows;
  store_cached_table(dir, table);
  CachedTable cached = load_cached_table(dir, source());
  ASSERT_TRUE(cached.table) << cached.why_not;
  EXPECT_EQ(cached.table->rows.size(), kRows.size());
  BenchSource other_device = source();
  other_device.renderer = "V3D";
  EXPECT_FALSE(load_cached_table(dir, other_device).table);  // another file
  BenchSource changed = source();
  changed.scene_hash = "cccc";
  cached = load_cached_table(dir, changed);
  EXPECT_FALSE(cached.table);
  EXPECT_NE(cached.why_not.find("stale"), std::string::npos);
  std::ofstream(cache_file_path(dir, source())) << "{ not json";
  EXPECT_FALSE(load_cached_table(dir, source()).table);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hatchlight::bench
