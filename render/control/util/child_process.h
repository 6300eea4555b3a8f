#pragma once
// Running untrusted work (a model file's import) in a child process under limits, so that a
// crash, a hang or a runaway allocation there ends the child, not the kiosk. The child is
// started with posix_spawn (vfork and exec: nothing of the parent's GL context, threads or heap
// is copied), its stdin and stdout on /dev/null, every other descriptor but stderr closed, the
// signal mask cleared and the dispositions reset; stderr is captured, bounded. The parent
// enforces the wall-clock limit with SIGKILL.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace hatchlight::util {

struct ChildLimits {
  // RLIMIT_AS (0: none). Not applied in sanitizer builds, whose shadow memory alone is
  // terabytes of address space.
  std::uint64_t address_space_bytes = std::uint64_t(2) << 30;
  std::uint32_t cpu_s = 120;            // RLIMIT_CPU: SIGXCPU at this many seconds of CPU (0: none)
  double wall_timeout_s = 120.0;        // then SIGKILL
  std::size_t max_stderr_bytes = 4096;  // kept of its stderr; the rest is read and dropped
};

// The status a child exits with when an allocation failed (std::bad_alloc caught in its main):
// under RLIMIT_AS, that is the limit reached.
constexpr int kChildOutOfMemoryStatus = 75;

struct ChildOutcome {
  enum class End { Exited, Signalled, TimedOut, NotStarted };
  End end = End::NotStarted;
  int exit_code = -1;       // End::Exited
  int signal = 0;           // End::Signalled
  std::string stderr_text;  // at most max_stderr_bytes
  std::string start_error;  // End::NotStarted: why
  double wall_s = 0.0;
  // False when prlimit was refused (a seccomp filter denying @resources, as the kiosk's unit
  // does): then only the wall-clock limit holds, unless the child set its own.
  bool limits_set = true;
};

// argv[0] is the executable's path. Blocks until the child ends or is killed. The limits are
// set twice: the parent sets them on the child with prlimit once it runs, and hands them over
// in $HATCHLIGHT_CHILD_LIMITS for a child of this project to set on itself first thing
// (apply_child_limits_from_environment), since its first allocations may come before prlimit.
ChildOutcome run_child_process(const std::vector<std::string>& argv, const ChildLimits& limits);

// In a child's main(), before anything else: sets the limits its parent handed over, if any.
void apply_child_limits_from_environment();

// Why a child that did not exit with 0 failed, for a message that names `who` ("the importer"):
// "the importer crashed (signal 11)", "the importer took longer than 120 s",
// "the importer used more than 120 s of CPU", "the importer ran out of memory (its limit is
// 2048 MiB)", "the importer exited with status 3".
std::string describe_child_failure(const ChildOutcome& outcome, const ChildLimits& limits,
                                   const std::string& who);

}  // namespace hatchlight::util
