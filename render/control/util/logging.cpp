#include "control/util/logging.h"

#include <charconv>
#include <cstdlib>
#include <memory>

#include <spdlog/cfg/env.h>
#include <spdlog/pattern_formatter.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <sys/stat.h>
#include <unistd.h>

namespace hatchlight::util {

namespace {

// "%*" in a pattern: the line's syslog priority digit.
class SyslogPriorityFlag : public spdlog::custom_flag_formatter {
 public:
  void format(const spdlog::details::log_msg& message, const std::tm&,
              spdlog::memory_buf_t& destination) override {
    destination.push_back(static_cast<char>('0' + syslog_priority(message.level)));
  }
  std::unique_ptr<custom_flag_formatter> clone() const override {
    return std::make_unique<SyslogPriorityFlag>();
  }
};

template <typename Number>
bool parse_whole(std::string_view text, Number& out) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), out);
  return error == std::errc() && end == text.data() + text.size() && !text.empty();
}

bool stderr_is_journal() {
  const char* stream = std::getenv("JOURNAL_STREAM");
  struct stat status {};
  return stream != nullptr && fstat(STDERR_FILENO, &status) == 0 &&
         journal_stream_is(stream, status.st_dev, status.st_ino);
}

}  // namespace

bool journal_stream_is(std::string_view journal_stream, dev_t dev, ino_t ino) {
  const std::size_t colon = journal_stream.find(':');
  if (colon == std::string_view::npos) return false;
  unsigned long long stream_dev = 0;
  unsigned long long stream_ino = 0;
  return parse_whole(journal_stream.substr(0, colon), stream_dev) &&
         parse_whole(journal_stream.substr(colon + 1), stream_ino) && stream_dev == dev &&
         stream_ino == ino;
}

int syslog_priority(spdlog::level::level_enum level) {
  switch (level) {
    case spdlog::level::critical:
      return 2;
    case spdlog::level::err:
      return 3;
    case spdlog::level::warn:
      return 4;
    case spdlog::level::info:
      return 6;
    default:  // debug, trace
      return 7;
  }
}

void start_logging(const std::string& program, const std::string& terminal_pattern) {
  if (stderr_is_journal()) {
    auto logger = spdlog::stderr_logger_mt(program);
    auto formatter = std::make_unique<spdlog::pattern_formatter>();
    formatter->add_flag<SyslogPriorityFlag>('*').set_pattern("<%*>%v");
    logger->set_formatter(std::move(formatter));
    spdlog::set_default_logger(std::move(logger));
  } else {
    spdlog::set_default_logger(spdlog::stderr_color_mt(program));
    spdlog::set_pattern(terminal_pattern);
  }
  spdlog::cfg::load_env_levels();
}

void add_log_level_option(CLI::App& app) {
  // Subcommands made after this inherit fallthrough: `PROGRAM run --log-level debug` works.
  app.fallthrough();
  app.add_option_function<std::string>(
         "--log-level",
         [](const std::string& level) { spdlog::set_level(spdlog::level::from_str(level)); },
         "log lines at this level and above (over SPDLOG_LEVEL)")
      ->check(CLI::IsMember({"trace", "debug", "info", "warning", "error", "critical", "off"}));
}

}  // namespace hatchlight::util
