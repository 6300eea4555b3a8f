#include "bench/bench_sweep.h"

#include <algorithm>
#include <string_view>

#include "control/technique_names.h"

namespace hatchlight::bench {
namespace {

// The main parameter of each technique and its values, full and quick.
struct Axis {
  std::string key;
  std::vector<int> full;
  std::vector<int> quick;
};

// Map sizes 256–4096 for the hard map, the cost driver of every map technique.
const Axis kMapSizes{"shadow.map_size", {256, 512, 1024, 2048, 4096}, {256, 1024, 4096}};
const Axis kPcfTaps{"pcf.taps", {1, 4, 8, 16, 32, 64}, {4, 16}};
const Axis kPcssSamples{"pcss.filter_samples", {4, 8, 16, 32, 64}, {4, 16}};
const Axis kAreaSamples{"area.samples", {1, 4, 16, 64, 256}, {4, 16, 64}};
// The map size the other techniques are swept at (the vocabulary's default).
constexpr int kSweptAtMapSizeTexels = 1024;

std::string token(const std::string& key, int value) { return key + "=" + std::to_string(value); }

void add_axis(std::vector<BenchCase>& cases, std::string_view technique, LightKind light,
              const Axis& axis, SweepSize size, const std::vector<std::string>& fixed) {
  for (int value : size == SweepSize::Full ? axis.full : axis.quick) {
    BenchCase c{std::string(technique), light, fixed};
    c.settings.push_back(token(axis.key, value));
    if (axis.key == kPcssSamples.key) c.settings.push_back(token("pcss.blocker_samples", value));
    std::sort(c.settings.begin(), c.settings.end());  // one label per setting
    cases.push_back(std::move(c));
  }
}

}  // namespace

const char* light_kind_name(LightKind kind) { return kind == LightKind::Hard ? "hard" : "soft"; }

std::vector<BenchCase> bench_sweep(SweepSize size) {
  using namespace control;
  const std::vector<std::string> at_map_size = {token(kMapSizes.key, kSweptAtMapSizeTexels)};
  std::vector<BenchCase> cases;
  const auto add_case = [&](std::string_view technique, LightKind light,
                            std::vector<std::string> settings) {
    cases.push_back({std::string(technique), light, std::move(settings)});
  };
  // Hard light: the hard techniques' parameters; pcss and area at radius 0 are hard too.
  add_case(kPlanarTechnique, LightKind::Hard, {});
  add_case(kVolumeTechnique, LightKind::Hard, {});
  add_axis(cases, kMapTechnique, LightKind::Hard, kMapSizes, size, {});
  add_axis(cases, kPcfTechnique, LightKind::Hard, kPcfTaps, size, at_map_size);
  if (size == SweepSize::Full) {
    add_axis(cases, kPcfTechnique, LightKind::Hard, kMapSizes, size, {token(kPcfTaps.key, 8)});
  }
  add_case(kPcssTechnique, LightKind::Hard, at_map_size);
  add_case(kAreaTechnique, LightKind::Hard, {token(kAreaSamples.key, 1), at_map_size[0]});
  // Soft light: the soft techniques' parameters against the hard ones at their defaults.
  add_case(kPlanarTechnique, LightKind::Soft, {});
  add_case(kVolumeTechnique, LightKind::Soft, {});
  add_case(kMapTechnique, LightKind::Soft, at_map_size);
  add_axis(cases, kPcfTechnique, LightKind::Soft, kPcfTaps, size, at_map_size);
  add_axis(cases, kPcssTechnique, LightKind::Soft, kPcssSamples, size, at_map_size);
  if (size == SweepSize::Full) {
    add_axis(cases, kPcssTechnique, LightKind::Soft, kMapSizes, size,
             {token(kPcssSamples.key, 16), token("pcss.blocker_samples", 16)});
  }
  add_axis(cases, kAreaTechnique, LightKind::Soft, kAreaSamples, size, at_map_size);
  // The full sweep's two axes of one technique meet at one point: measure it once.
  std::vector<BenchCase> unique;
  for (BenchCase& c : cases) {
    const auto same = [&](const BenchCase& u) {
      return u.light == c.light && case_label(u) == case_label(c);
    };
    if (std::find_if(unique.begin(), unique.end(), same) == unique.end())
      unique.push_back(std::move(c));
  }
  return unique;
}

std::string settings_text(const BenchCase& bench_case) {
  std::string text;
  for (const std::string& s : bench_case.settings) text += (text.empty() ? "" : " ") + s;
  return text;
}

std::string case_label(const BenchCase& bench_case) {
  return bench_case.settings.empty() ? bench_case.technique
                                     : bench_case.technique + " " + settings_text(bench_case);
}

}  // namespace hatchlight::bench
