#include "app/render_command.h"

#include "app/display_options.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <spdlog/fmt/fmt.h>

#include "kiosk/auto_technique.h"
#include "kiosk/control_sweep.h"
#include "kiosk/exhibit.h"
#include "kiosk/process_memory.h"
#ifdef HATCHLIGHT_HAVE_MIXED
#include "kiosk/plate_feed.h"
#endif
#include "control/util/monotonic_clock.h"
#include "control/technique_names.h"
#include "control/vocabulary.h"
#include "frame/frame_settings.h"
#include "frame/frame_stats.h"
#include "image/image_files.h"
#include "scene/model_detail.h"
#include "scene/scene_controls.h"

namespace hatchlight::app {
namespace {

#ifdef HATCHLIGHT_HAVE_MIXED
// How long a frame waits for its plate frame (a paced file source delivers within 1/fps).
constexpr int kPlateWaitMs = 2000;
#endif

struct RenderOptions {
  ExhibitOptions exhibit;
  std::string platform = "surfaceless";
  int frames = 1;
  std::vector<std::string> aux;  // visibility, tone, reflection
  std::string out_dir;
  std::string sweep;  // KEY=FROM:TO, linearly over the frames
  bool pass_timing = false;
  AutoTechniqueSettings auto_technique;
  DisplayTransformFlags transform;
};

int run_render(const RenderOptions& options) {
  // Checked whole before the scene loads and before any frame is written.
  std::optional<ControlSweep> sweep;
  if (!options.sweep.empty()) sweep = parse_control_sweep(options.sweep);
  ExhibitOptions exhibit_options = options.exhibit;
  exhibit_options.platform = platform::parse_platform_kind(options.platform);
  exhibit_options.shown_style_only = true;  // no control a frame changes is the style
  exhibit_options.display.transform = options.transform.over({});
  Exhibit exhibit = open_exhibit(exhibit_options);
  platform::DisplayPlatform& display = *exhibit.display;
  frame::Renderer& renderer = *exhibit.renderer;
  const frame::FrameSettings opening = frame::resolve_frame_settings(exhibit.controls);
  if (opening.technique == control::kAutoTechnique) {
    choose_auto_technique(renderer, options.auto_technique);
  }
  auto wants = [&](std::string_view name) {
    return std::find(options.aux.begin(), options.aux.end(), name) != options.aux.end();
  };
  const bool write_visibility = wants("visibility");
  const bool write_tone = wants("tone");
  const bool write_reflection = wants("reflection");
  if (!options.out_dir.empty()) std::filesystem::create_directories(options.out_dir);

  renderer.set_pass_timing(options.pass_timing);
#ifdef HATCHLIGHT_HAVE_MIXED
  // mode=mixed: each frame over the next plate frame (composited before the frame's timer runs).
  std::optional<PlateFeed> plate_feed;
  if (opening.mode == frame::FrameMode::Mixed) {
    plate_feed.emplace(renderer.scene(), float(renderer.width_px()) / float(renderer.height_px()),
                       std::int64_t(control::monotonic_ns()));
  }
#endif
  frame::FrameStats stats;
  for (int i = 0; i < options.frames; ++i) {
#ifdef HATCHLIGHT_HAVE_MIXED
    if (plate_feed) plate_feed->next(exhibit.controls, renderer, kPlateWaitMs);
#endif
    uint64_t start_ns = control::monotonic_ns();
    if (sweep) {
      control::ChangeSet changes = scene::apply_tokens(
          exhibit.controls, {swept_assignment(*sweep, i, options.frames)}, "--sweep");
      renderer.invalidate(frame::passes_invalidated_by(changes));
    }
    frame::PassesRun ran = renderer.render(exhibit.controls);
    // Offscreen, presenting is the turn (if any): only for a frame that drew something.
    if (ran.gbuffer || ran.visibility || ran.shading) display.present(picture_of(renderer));
    glFinish();
    if (options.pass_timing) {
      std::cerr << fmt::format(
          "frame {}: gbuffer {:.1f} ms, visibility {:.1f} ms, shading {:.1f} ms\n", i,
          ran.gbuffer_ms, ran.visibility_ms, ran.shading_ms);
    }
    stats.add_frame_ms(double(control::monotonic_ns() - start_ns) / 1e6);
    // What the first frame's shader compiles freed, before the second frame's ink cache.
    if (i == 0) release_freed_memory();
    if (options.out_dir.empty()) continue;
    std::string stem = fmt::format("{}/{{}}-{:04d}", options.out_dir, i);
    // The frame as the screen shows it; the --aux buffers are the picture's, not turned.
    image::write_file_atomically(
        fmt::format(fmt::runtime(stem), "frame") + ".png",
        image::encode_png_rgb(display.read_shown_rgba(picture_of(renderer)), display.width_px(),
                              display.height_px()));
    if (write_visibility) {
      image::write_file_atomically(
          fmt::format(fmt::runtime(stem), "visibility") + ".pfm",
          image::encode_pfm(renderer.read_visibility(), renderer.width_px(), renderer.height_px()));
    }
    if (write_tone) {
      image::write_file_atomically(fmt::format(fmt::runtime(stem), "tone") + ".pfm",
                                   image::encode_pfm(renderer.read_tone_target(exhibit.controls),
                                                     renderer.width_px(), renderer.height_px()));
    }
    if (write_reflection) {
      image::write_file_atomically(
          fmt::format(fmt::runtime(stem), "reflection") + ".pfm",
          image::encode_pfm(renderer.read_reflection_visibility(exhibit.controls),
                            renderer.width_px(), renderer.height_px()));
    }
  }
  std::cout << stats.summary(std::string(renderer.active_technique()), frame::peak_rss_kb())
            << " triangles=" << scene::triangles_field(renderer.scene()) << std::endl;
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* command = app.add_subcommand("render", "render frames of a scene to PNG");
  command->add_option("--scene", options->exhibit.scene, "scene name or .toml file")
      ->capture_default_str();
  command->add_option("--set", options->exhibit.set, "control K=V (repeatable)");
  command->add_option("--technique", options->exhibit.technique, "shadow technique");
  command->add_option("--width", options->exhibit.display.offscreen.width_px, "width in pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  command->add_option("--height", options->exhibit.display.offscreen.height_px, "height in pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  command->add_option("--frames", options->frames, "frames to render")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  command
      ->add_option("--aux", options->aux,
                   "extra buffers per frame: visibility, tone, reflection (the visibility seen in "
                   "mirrors; comma-separated; the picture's, not turned by --rotation or --mirror)")
      ->delimiter(',')
      ->check(CLI::IsMember({"visibility", "tone", "reflection"}));
  command->add_option("--out", options->out_dir, "output folder (omit to only time frames)");
  command->add_option("--sweep", options->sweep, "KEY=FROM:TO: move a control over the frames");
  command->add_flag("--pass-timing", options->pass_timing,
                    "print each pass's time (stalls between passes)");
  command
      ->add_option("--cache-dir", options->auto_technique.cache_dir,
                   "technique=auto: where `hatchlight bench --cache-dir` left its tables")
      ->capture_default_str();
  command
      ->add_option("--frame-budget-ms", options->auto_technique.frame_budget_ms,
                   "technique=auto: the most accurate technique whose frame fits this")
      ->check(CLI::Range(0.1, 10000.0))
      ->capture_default_str();
  command->add_option("--platform", options->platform, "surfaceless or device")
      ->check(CLI::IsMember({"surfaceless", "device"}))
      ->capture_default_str();
  add_display_transform_options(*command, options->transform);
  command->callback([options] {
    if (int code = run_render(*options); code != 0) throw CLI::RuntimeError(code);
  });
}

}  // namespace hatchlight::app
