#include "app/bench_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include "kiosk/auto_technique.h"
#include "kiosk/exhibit.h"
#include "kiosk/renderer_config.h"
#include "bench/bench_cache.h"
#include "bench/bench_sweep.h"
#include "bench/bench_table.h"
#include "bench/frame_budget.h"
#include "bench/pareto_plot.h"
#include "control/vocabulary.h"
#include "gl/frame_timer.h"
#include "image/image_files.h"
#include "reference/scene_view.h"
#include "reference/scene_view_cli.h"
#include "reference/visibility_image.h"
#include "scene/scene_controls.h"

namespace hatchlight::app {
namespace {

// The soft light when the scene's own light has no size: the vocabulary's light.radius.
constexpr double kDefaultSoftRadiusM = 0.2;

struct BenchOptions {
  reference::SceneViewOptions view;
  std::string out_dir;
  std::string cache_dir;
  bool quick = false;
  int frames = 30;
  int strata_per_axis = 32;  // --quick without --samples: kQuickStrataPerAxis
  std::string platform = "surfaceless";
  bool if_stale = false;
  std::string previous;  // a bench.json whose front pareto.svg draws beside the new one
};

// The table of --previous, read before anything is measured so a wrong path fails at once.
std::optional<bench::BenchTable> read_previous_table(const std::string& path) {
  if (path.empty()) return std::nullopt;
  const std::optional<std::string> text = image::read_whole_file(path);
  if (!text) throw std::runtime_error(path + ": --previous: cannot read the file");
  return bench::decode_json(*text, path);
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

std::string light_token(bench::LightKind light, double soft_radius_m) {
  return fmt::format("light.radius={}", light == bench::LightKind::Hard ? 0.0 : soft_radius_m);
}

// One line per case on stderr; redrawn in place when stderr is a terminal.
class ProgressBar {
 public:
  explicit ProgressBar(size_t total) : total_(total), terminal_(isatty(STDERR_FILENO) != 0) {}
  void show(size_t done, const std::string& what) const {
    constexpr size_t kWidth = 30;
    const size_t filled = total_ ? done * kWidth / total_ : kWidth;
    std::cerr << fmt::format("{}[{}{}] {:3}/{} {}{}", terminal_ ? "\r\033[K" : "",
                             std::string(filled, '#'), std::string(kWidth - filled, '.'), done,
                             total_, what, terminal_ ? "" : "\n")
              << std::flush;
  }
  void finish() const {
    if (terminal_) std::cerr << "\n";
  }

 private:
  size_t total_;
  bool terminal_;
};

// The quick sweep's soft reference: 16×16 stratified rays a pixel instead of 32×32. The soft
// reference was 73 of a quick run's 167 s (943 M rays at 1280×720). Jittered strata err only
// where the light's edge crosses them: about 1/(2·N^1.5) a penumbra pixel, 1/128 at N = 16
// (1/360 at 32), and only penumbra pixels carry it. The table records the strata
// (reference_strata); --samples still sets them.
constexpr int kQuickStrataPerAxis = 16;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Timing {
  double median_ms = 0.0;
  double p95_ms = 0.0;
};

Timing summarise(std::vector<double> frame_ms) {
  std::sort(frame_ms.begin(), frame_ms.end());
  const auto at = [&](double q) { return frame_ms[size_t(q * double(frame_ms.size() - 1) + 0.5)]; };
  return {at(0.5), at(0.95)};
}

// A moving light's frame (visibility and ink; the G-buffer is kept), warmed up, then timed,
// as many frames as `budget` asks.
bench::BenchRow measure(Exhibit& exhibit, const control::ControlState& base,
                        const bench::BenchCase& bench_case, double soft_radius_m,
                        const bench::FrameBudget& budget, gl::FrameTimer& timer) {
  control::ControlState controls = base;
  std::vector<std::string> tokens = bench_case.settings;
  tokens.push_back("technique=" + bench_case.technique);
  tokens.push_back(light_token(bench_case.light, soft_radius_m));
  scene::apply_tokens(controls, tokens, "bench");
  frame::Renderer& renderer = *exhibit.renderer;
  renderer.invalidate(frame::StalePasses::all());
  const auto draw = [&] {
    renderer.invalidate({.gbuffer = false, .visibility = true, .shading = true});
    timer.begin();
    renderer.render(controls);
    return timer.end();
  };
  double warm_up_ms = 0.0, timed_wall_ms = 0.0;
  for (int i = 0; bench::wants_warm_up_frame(budget, i, warm_up_ms); ++i) {
    warm_up_ms += draw().wall_ms;
  }
  std::vector<double> frame_ms, wall_ms;
  while (bench::wants_timed_frame(budget, int(frame_ms.size()), timed_wall_ms)) {
    const gl::FrameTimer::Lap lap = draw();
    frame_ms.push_back(lap.ms);
    wall_ms.push_back(lap.wall_ms);
    timed_wall_ms += lap.wall_ms;
  }
  bench::BenchRow row;
  row.bench_case = bench_case;
  const Timing timing = summarise(frame_ms);
  row.median_ms = timing.median_ms;
  row.p95_ms = timing.p95_ms;
  row.wall_median_ms = summarise(wall_ms).median_ms;
  row.frames = int(frame_ms.size());
  row.timer = timer.uses_gpu_queries() ? "gpu" : "wall";
  row.shown = std::string(renderer.active_technique());
  return row;
}

int run_bench(const BenchOptions& options) {
  const std::optional<bench::BenchTable> previous = read_previous_table(options.previous);
  ExhibitOptions exhibit_options;
  exhibit_options.scene = options.view.scene;
  exhibit_options.set = options.view.set;
  exhibit_options.platform = platform::parse_platform_kind(options.platform);
  exhibit_options.display.offscreen = {options.view.width_px, options.view.height_px};
  exhibit_options.shown_style_only = true;  // the sweep's rows set techniques, never the style
  Exhibit exhibit = open_exhibit(exhibit_options);

  bench::BenchTable table;
  table.source = bench_source_of(*exhibit.renderer);
  bench::BenchSource& source = table.source;
  if (options.if_stale && !options.cache_dir.empty()) {
    const bench::CachedTable cached = bench::load_cached_table(options.cache_dir, source);
    if (cached.table) {
      std::cout << bench::cache_file_path(options.cache_dir, source)
                << ": fresh, not measured again\n";
      return 0;
    }
    spdlog::info("measuring: {}", cached.why_not);
  }
  const double scene_radius_m = scene::resolve_light_controls(exhibit.controls).radius_m;
  const double soft_radius_m = scene_radius_m > 0.0 ? scene_radius_m : kDefaultSoftRadiusM;
  source.soft_radius_m = float(soft_radius_m);
  source.reference_strata = options.strata_per_axis;
  source.measured_utc = utc_now();

  const std::vector<bench::BenchCase> cases =
      bench::bench_sweep(options.quick ? bench::SweepSize::Quick : bench::SweepSize::Full);
  const bench::FrameBudget budget = options.quick ? bench::quick_frame_budget(options.frames)
                                                  : bench::fixed_frame_budget(options.frames);
  ProgressBar progress(cases.size() + 2);
  gl::FrameTimer timer;
  const auto started = std::chrono::steady_clock::now();
  size_t done = 0;
  // The reference's camera hits and casters' BVH, the same for both lights: made once, from
  // the scene the renderer draws.
  const scene::Scene& scene = exhibit.renderer->scene();
  const std::vector<reference::SurfaceHit> hits = reference::visible_surfaces(
      scene, reference::camera_view(scene, options.view.width_px, options.view.height_px));
  const reference::LightVisibility casters = reference::scene_casters(scene);
  for (bench::LightKind light : {bench::LightKind::Hard, bench::LightKind::Soft}) {
    // The exact visibility once per light, reused by every case under it.
    progress.show(done, fmt::format("reference, {} light", bench::light_kind_name(light)));
    control::ControlState light_controls = exhibit.controls;
    scene::apply_tokens(light_controls, {light_token(light, soft_radius_m)}, "bench");
    reference::LightSampling sampling;
    sampling.mode =
        light == bench::LightKind::Hard ? reference::LightMode::Hard : reference::LightMode::Area;
    sampling.strata_per_axis = options.strata_per_axis;
    const auto reference_started = std::chrono::steady_clock::now();
    const std::vector<float> exact =
        reference::surface_visibility(scene, casters, hits, options.view.width_px,
                                      reference::reference_light(scene, light_controls), sampling);
    spdlog::info("reference, {} light: {:.1f} s", bench::light_kind_name(light),
                 seconds_since(reference_started));
    ++done;
    for (const bench::BenchCase& bench_case : cases) {
      if (bench_case.light != light) continue;
      progress.show(done, fmt::format("{}, {} light", bench::case_label(bench_case),
                                      bench::light_kind_name(light)));
      const auto case_started = std::chrono::steady_clock::now();
      bench::BenchRow row =
          measure(exhibit, exhibit.controls, bench_case, soft_radius_m, budget, timer);
      spdlog::info("{}, {} light: {} frames, {:.1f} s", bench::case_label(bench_case),
                   bench::light_kind_name(light), row.frames, seconds_since(case_started));
      row.error = bench::compare_visibility(exhibit.renderer->read_visibility(), exact);
      table.rows.push_back(std::move(row));
      ++done;
    }
  }
  progress.show(done, "done");
  progress.finish();
  bench::mark_pareto_fronts(table.rows);

  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    image::write_file_atomically(options.out_dir + "/bench.json", bench::encode_json(table));
    image::write_file_atomically(options.out_dir + "/bench.csv", bench::encode_csv(table));
    image::write_file_atomically(options.out_dir + "/bench.md", bench::encode_markdown(table));
    image::write_file_atomically(options.out_dir + "/pareto.svg",
                                 bench::encode_pareto_svg(table, previous ? &*previous : nullptr));
  }
  if (!options.cache_dir.empty()) {
    bench::store_cached_table(options.cache_dir, table);
    std::cout << bench::cache_file_path(options.cache_dir, source) << "\n";
  }
  const double elapsed_s = seconds_since(started);
  std::cout << fmt::format("bench {} {}x{}: {} cases in {:.0f} s ({} timer){}\n", source.scene,
                           source.width_px, source.height_px, table.rows.size(), elapsed_s,
                           timer.uses_gpu_queries() ? "gpu" : "wall",
                           options.out_dir.empty() ? "" : " -> " + options.out_dir);
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* command = app.add_subcommand(
      "bench", "every technique's time per frame against its error from the exact reference");
  reference::add_scene_view_options(*command, options->view);
  command->add_option("--out", options->out_dir,
                      "folder for bench.csv, bench.json, bench.md, pareto.svg");
  command->add_option("--cache-dir", options->cache_dir,
                      "also store the table where technique=auto looks for it");
  command->add_flag("--quick", options->quick, "every technique, fewer parameter values");
  command
      ->add_option("--frames", options->frames,
                   "timed frames per setting (after 3 warm-up; --quick: fewer for a slow "
                   "setting, at least 7 frames and 2.5 s)")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  command
      ->add_option("--samples", options->strata_per_axis,
                   "soft reference: N for N×N stratified rays per pixel (--quick: 16)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  command->add_option("--platform", options->platform, "surfaceless or device")
      ->check(CLI::IsMember({"surfaceless", "device"}))
      ->capture_default_str();
  auto config_path = std::make_shared<std::string>();
  command->add_option("--config", *config_path,
                      "take the scene, display size and [auto] cache_dir from this hatchlight.toml "
                      "(flags given as well win)");
  command->add_option("--previous", options->previous,
                      "a bench.json (the last release's: docs/bench/bench.json) whose Pareto "
                      "front pareto.svg shows beside the new one");
  command->add_flag("--if-stale", options->if_stale,
                    "with a cache: measure only when its table is missing or stale");
  command->callback([options, config_path, command] {
    if (!config_path->empty()) {
      const RendererConfig config = load_renderer_config(*config_path);
      if (command->count("--scene") == 0) options->view.scene = config.scene;
      if (command->count("--width") == 0) options->view.width_px = config.width_px;
      if (command->count("--height") == 0) options->view.height_px = config.height_px;
      if (command->count("--cache-dir") == 0) options->cache_dir = config.auto_technique.cache_dir;
    }
    if (options->out_dir.empty() && options->cache_dir.empty()) {
      throw CLI::ValidationError("--out", "give --out DIR or --cache-dir DIR (or both)");
    }
    if (options->quick && command->count("--samples") == 0) {
      options->strata_per_axis = kQuickStrataPerAxis;
    }
    if (int code = run_bench(*options); code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace hatchlight::app
