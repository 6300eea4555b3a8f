// `hatchlight bench` end to end at a tiny resolution (cheap: the figures are not the point,
// the outputs' shape and consistency are), then technique=auto choosing from the very table it
// measured: `hatchlight render --technique auto` must draw what the chooser picks from it.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/bench_cache.h"
#include "bench/bench_table.h"
#include "bench/technique_choice.h"

namespace hatchlight::bench {
namespace {

constexpr const char* kSize = "--width 96 --height 54";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t count_lines(const std::string& text, const std::string& prefix) {
  size_t n = 0;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) n += line.starts_with(prefix);
  return n;
}

class BenchCommand : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(::testing::TempDir() + "/bench_command_test");
    std::filesystem::remove_all(*dir_);
    const std::string command = std::string(HATCHLIGHT_BINARY) + " bench --scene default --quick " +
                                kSize + " --frames 2 --samples 4 --out " + *dir_ +
                                "/out --cache-dir " + *dir_ + "/cache > " + *dir_ + ".stdout 2> " +
                                *dir_ + ".stderr";
    status_ = std::system(command.c_str());
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static BenchTable table() {
    return decode_json(read_text(*dir_ + "/out/bench.json"), "bench.json");
  }
  // Runs `hatchlight render --technique auto`; returns its log (which names the choice).
  static std::string render_auto(const std::string& extra, const std::string& cache = "/cache") {
    const std::string log = *dir_ + ".render.stderr";
    const std::string command = std::string(HATCHLIGHT_BINARY) + " render --scene default " +
                                kSize + " --technique auto --cache-dir " + *dir_ + cache + " " +
                                extra + " > " + *dir_ + ".render.stdout 2> " + log;
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    return read_text(log) + read_text(*dir_ + ".render.stdout");
  }
  static std::string* dir_;
  static int status_;
};
std::string* BenchCommand::dir_ = nullptr;
int BenchCommand::status_ = -1;

TEST_F(BenchCommand, WritesEveryOutput) {
  ASSERT_EQ(status_, 0) << read_text(*dir_ + ".stderr");
  for (const char* file : {"bench.json", "bench.csv", "bench.md", "pareto.svg"}) {
    EXPECT_TRUE(std::filesystem::file_size(*dir_ + "/out/" + file) > 0) << file;
  }
  const std::string progress = read_text(*dir_ + ".stderr");
  EXPECT_NE(progress.find("] "), std::string::npos) << "no progress bar on stderr";
}

TEST_F(BenchCommand, EveryTechniqueUnderBothLightsWithSaneFigures) {
  ASSERT_EQ(status_, 0);
  const BenchTable t = table();
  EXPECT_EQ(t.source.width_px, 96);
  std::set<std::pair<std::string, LightKind>> seen;
  for (const BenchRow& r : t.rows) {
    seen.insert({r.bench_case.technique, r.bench_case.light});
    EXPECT_GT(r.median_ms, 0.0) << case_label(r.bench_case);
    EXPECT_GE(r.p95_ms, r.median_ms);
    EXPECT_GT(r.wall_median_ms, 0.0);
    EXPECT_EQ(r.frames, 2);
    EXPECT_GT(r.error.compared_px, 96u * 54u / 8u);
    EXPECT_EQ(r.error.non_finite_px, 0u);
    EXPECT_EQ(r.shown, r.bench_case.technique) << "a fallback was measured";
    EXPECT_GE(r.error.mismatch_fraction, 0.0);
    EXPECT_LE(r.error.mismatch_fraction, 1.0);
  }
  for (const char* technique : {"planar", "volume", "map", "pcf", "pcss", "area"}) {
    EXPECT_TRUE(seen.contains({technique, LightKind::Hard})) << technique;
    EXPECT_TRUE(seen.contains({technique, LightKind::Soft})) << technique;
  }
}

TEST_F(BenchCommand, ParetoFrontIsExactlyTheUndominatedRows) {
  ASSERT_EQ(status_, 0);
  const BenchTable t = table();
  for (const BenchRow& a : t.rows) {
    bool dominated = false;
    for (const BenchRow& b : t.rows) {
      if (b.bench_case.light != a.bench_case.light) continue;
      dominated =
          dominated || (b.median_ms <= a.median_ms && headline_error(b) <= headline_error(a) &&
                        (b.median_ms < a.median_ms || headline_error(b) < headline_error(a)));
    }
    EXPECT_EQ(a.pareto, !dominated) << case_label(a.bench_case);
  }
}

TEST_F(BenchCommand, CsvMarkdownSvgAndCacheAgreeWithTheJson) {
  ASSERT_EQ(status_, 0);
  const BenchTable t = table();
  EXPECT_EQ(count_lines(read_text(*dir_ + "/out/bench.csv"), ""), t.rows.size() + 1);
  EXPECT_EQ(count_lines(read_text(*dir_ + "/out/bench.md"), "| hard |") +
                count_lines(read_text(*dir_ + "/out/bench.md"), "| soft |"),
            t.rows.size());
  const std::string svg = read_text(*dir_ + "/out/pareto.svg");
  EXPECT_TRUE(svg.starts_with("<svg ") && svg.ends_with("</svg>\n"));
  size_t circles = 0;
  for (size_t at = svg.find("<circle cx"); at != std::string::npos;
       at = svg.find("<circle cx", at + 1))
    ++circles;
  EXPECT_EQ(circles, t.rows.size() + 6) << "one point per row, one legend dot per technique";
  const CachedTable cached = load_cached_table(*dir_ + "/cache", t.source);
  ASSERT_TRUE(cached.table) << cached.why_not;
  EXPECT_EQ(cached.table->rows.size(), t.rows.size());
}

// The default exhibit's light has a size (0.2 m): soft rows; with light.radius=0, hard ones.
TEST_F(BenchCommand, AutoDrawsWhatTheChooserPicksFromTheMeasuredTable) {
  ASSERT_EQ(status_, 0);
  const BenchTable t = table();
  for (LightKind light : {LightKind::Soft, LightKind::Hard}) {
    for (double budget_ms : {1e4, 0.1}) {
      const std::optional<TechniqueChoice> expected = choose_technique(t.rows, light, budget_ms);
      ASSERT_TRUE(expected);
      std::string extra = "--frame-budget-ms " + std::to_string(budget_ms);
      if (light == LightKind::Hard) extra += " --set light.radius=0";
      const std::string log = render_auto(extra);
      const std::string line = std::string("technique=auto, ") + light_kind_name(light) +
                               " light: " + case_label(expected->bench_case) + " (";
      EXPECT_NE(log.find(line), std::string::npos) << "expected '" << line << "' in\n" << log;
      EXPECT_NE(log.find("technique=" + expected->bench_case.technique + " "), std::string::npos)
          << log;
    }
  }
}

TEST_F(BenchCommand, AutoWithoutATableShowsPcfAndSaysWhy) {
  const std::string log = render_auto("", "/nowhere");
  EXPECT_NE(log.find("not measured yet"), std::string::npos) << log;
  EXPECT_NE(log.find("technique=pcf "), std::string::npos) << log;
}

}  // namespace
}  // namespace hatchlight::bench
