#pragma once
// Where both programs' log lines go. Under systemd, stderr is the journal's stream (systemd
// names it in JOURNAL_STREAM): each line then starts with its syslog priority ("<4>" for a
// warning, sd-daemon(3)), so `journalctl -p warning` finds exactly the warnings, and carries no
// timestamp of its own (the journal keeps one). Elsewhere (a terminal, a test's log file) lines
// keep the program's own pattern. The level: SPDLOG_LEVEL, then --log-level over it.
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <spdlog/common.h>
#include <sys/types.h>

namespace hatchlight::util {

// Whether JOURNAL_STREAM's value ("DEVICE:INODE", decimal) names the file (dev, ino).
bool journal_stream_is(std::string_view journal_stream, dev_t dev, ino_t ino);
// The syslog priority of a spdlog level: critical 2, error 3, warning 4, info 6, debug 7.
int syslog_priority(spdlog::level::level_enum level);

// Sets the default logger `program` on stderr: journal lines when stderr is the journal's
// stream, otherwise `terminal_pattern` (spdlog pattern syntax). Then applies SPDLOG_LEVEL.
void start_logging(const std::string& program, const std::string& terminal_pattern);
// `--log-level trace|debug|info|warning|error|critical|off` on `app` and, through fallthrough,
// after any of its subcommands; call before adding them.
void add_log_level_option(CLI::App& app);

}  // namespace hatchlight::util
