// hatchlight: the renderer. Its subcommands: docs/architecture.md, "Where a change goes".
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/cfg/env.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "app/bench_command.h"
#include "app/ctl_command.h"
#include "app/export_command.h"
#include "app/reference_command.h"
#include "app/render_command.h"
#include "app/run_command.h"
#ifdef HATCHLIGHT_HAVE_MR
#include "mr/mr_detect_command.h"
#endif

int main(int argc, char** argv) {
  // Logs go to stderr (journald keeps them); stdout carries results only.
  spdlog::set_default_logger(spdlog::stderr_color_mt("hatchlight"));
  spdlog::set_pattern("%^%l%$ %v");
  spdlog::cfg::load_env_levels();  // SPDLOG_LEVEL=debug for diagnosis (and the room test)
  CLI::App app("hatchlight: real-time pen-and-ink shadows for exhibits");
  app.set_version_flag("--version", std::string("hatchlight ") + HATCHLIGHT_VERSION);
  app.require_subcommand(1);
  hatchlight::app::add_run_command(app);
  hatchlight::app::add_render_command(app);
  hatchlight::app::add_ctl_command(app);
  hatchlight::app::add_reference_command(app);
  hatchlight::app::add_export_command(app);
  hatchlight::app::add_bench_command(app);
#ifdef HATCHLIGHT_HAVE_MR
  hatchlight::mr::add_mr_detect_command(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const std::exception& error) {
    spdlog::error("{}", error.what());
    return 1;
  }
  return 0;
}
