#include "control/util/child_process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "control/util/unique_fd.h"

extern char** environ;

namespace hatchlight::util {
namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitizerBuild = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
constexpr bool kSanitizerBuild = true;
#else
constexpr bool kSanitizerBuild = false;
#endif
#else
constexpr bool kSanitizerBuild = false;
#endif

// Without pidfd_open (kernels before 5.3) the wait polls the child this often.
constexpr int kChildPollInterval_ms = 5;

std::string errno_text(const char* what, int code) {
  return std::string(what) + ": " + std::strerror(code);
}

// Spawn attributes: the child's signals as a fresh process's (the kiosk blocks SIGTERM and
// SIGHUP for its signalfd; a blocked mask is inherited across exec).
struct SpawnSetup {
  posix_spawnattr_t attributes;
  posix_spawn_file_actions_t actions;
  SpawnSetup(int stderr_write_fd, int stderr_read_fd) {
    posix_spawnattr_init(&attributes);
    sigset_t none, all;
    sigemptyset(&none);
    sigfillset(&all);
    posix_spawnattr_setsigmask(&attributes, &none);
    posix_spawnattr_setsigdefault(&attributes, &all);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, stderr_write_fd, 2);
    posix_spawn_file_actions_addclose(&actions, stderr_read_fd);
#if defined(__GLIBC__) && (__GLIBC__ > 2 || (__GLIBC__ == 2 && __GLIBC_MINOR__ >= 34))
    // The kiosk's sockets, eventfds and DRM descriptors are not the child's business.
    posix_spawn_file_actions_addclosefrom_np(&actions, 3);
#endif
  }
  ~SpawnSetup() {
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
  }
};

constexpr const char* kLimitsVariable = "HATCHLIGHT_CHILD_LIMITS";

// pid 0: this process. False when a limit could not be set.
bool apply_limits(pid_t pid, std::uint64_t address_space_bytes, std::uint32_t cpu_s) {
  bool set = true;
  if (address_space_bytes > 0 && !kSanitizerBuild) {
    const rlimit address_space{address_space_bytes, address_space_bytes};
    set = ::prlimit(pid, RLIMIT_AS, &address_space, nullptr) == 0 && set;
  }
  if (cpu_s > 0) {
    // SIGXCPU at the soft limit, SIGKILL a second later should it be caught.
    const rlimit cpu{cpu_s, rlim_t(cpu_s) + 1};
    set = ::prlimit(pid, RLIMIT_CPU, &cpu, nullptr) == 0 && set;
  }
  const rlimit no_core{0, 0};  // a crash is expected here: no core dump to write or collect
  ::prlimit(pid, RLIMIT_CORE, &no_core, nullptr);
  return set;
}

// The parent's environment, with the limits for the child to set on itself.
std::vector<std::string> child_environment(const ChildLimits& limits) {
  std::vector<std::string> variables;
  const std::string prefix = std::string(kLimitsVariable) + "=";
  for (char** variable = environ; *variable != nullptr; ++variable) {
    if (std::strncmp(*variable, prefix.c_str(), prefix.size()) != 0) variables.push_back(*variable);
  }
  variables.push_back(prefix + std::to_string(limits.address_space_bytes) + "," +
                      std::to_string(limits.cpu_s));
  return variables;
}

void keep_stderr(int fd, std::string& kept, std::size_t max_bytes) {
  char buffer[4096];
  while (true) {
    const ssize_t got = ::read(fd, buffer, sizeof(buffer));
    if (got <= 0) return;
    const std::size_t room = max_bytes - std::min(max_bytes, kept.size());
    kept.append(buffer, std::min(room, std::size_t(got)));
  }
}

}  // namespace

ChildOutcome run_child_process(const std::vector<std::string>& argv, const ChildLimits& limits) {
  ChildOutcome outcome;
  const auto start = std::chrono::steady_clock::now();
  auto elapsed_s = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (argv.empty()) {
    outcome.start_error = "no program";
    return outcome;
  }
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {
    outcome.start_error = errno_text("pipe", errno);
    return outcome;
  }
  control::UniqueFd stderr_read(pipe_fds[0]), stderr_write(pipe_fds[1]);
  std::vector<char*> args, env;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  const std::vector<std::string> variables = child_environment(limits);
  for (const std::string& variable : variables) env.push_back(const_cast<char*>(variable.c_str()));
  env.push_back(nullptr);
  pid_t pid = -1;
  {
    SpawnSetup setup(stderr_write.get(), stderr_read.get());
    const int error =
        ::posix_spawn(&pid, args[0], &setup.actions, &setup.attributes, args.data(), env.data());
    if (error != 0) {
      outcome.start_error = errno_text("posix_spawn", error);
      return outcome;
    }
  }
  outcome.limits_set = apply_limits(pid, limits.address_space_bytes, limits.cpu_s);
  stderr_write.reset();  // EOF on the pipe once the child is gone
  ::fcntl(stderr_read.get(), F_SETFL, O_NONBLOCK);
  control::UniqueFd child(static_cast<int>(::syscall(SYS_pidfd_open, pid, 0)));

  int status = 0;
  bool reaped = false, pipe_open = true;
  while (!reaped) {
    const double left_s = limits.wall_timeout_s - elapsed_s();
    if (left_s <= 0.0) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      outcome.end = ChildOutcome::End::TimedOut;
      outcome.stderr_text.resize(std::min(outcome.stderr_text.size(), limits.max_stderr_bytes));
      outcome.wall_s = elapsed_s();
      return outcome;
    }
    pollfd fds[2] = {{pipe_open ? stderr_read.get() : -1, POLLIN, 0}, {child.get(), POLLIN, 0}};
    int timeout_ms = static_cast<int>(std::ceil(left_s * 1e3));
    if (!child.valid()) timeout_ms = std::min(timeout_ms, kChildPollInterval_ms);
    const int ready = ::poll(fds, 2, timeout_ms);
    if (ready < 0 && errno != EINTR) break;
    if (pipe_open && (fds[0].revents & (POLLIN | POLLHUP | POLLERR))) {
      keep_stderr(stderr_read.get(), outcome.stderr_text, limits.max_stderr_bytes);
      if (!(fds[0].revents & POLLIN)) pipe_open = false;
    }
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) reaped = true;
    if (done < 0 && errno == ECHILD) {
      // SIGCHLD set to SIG_IGN somewhere in the process: the child was reaped unseen.
      outcome.start_error = "its exit status was lost (SIGCHLD is ignored in this process)";
      outcome.wall_s = elapsed_s();
      return outcome;
    }
  }
  if (!reaped) ::waitpid(pid, &status, 0);
  keep_stderr(stderr_read.get(), outcome.stderr_text, limits.max_stderr_bytes);
  outcome.wall_s = elapsed_s();
  if (WIFSIGNALED(status)) {
    outcome.end = ChildOutcome::End::Signalled;
    outcome.signal = WTERMSIG(status);
  } else {
    outcome.end = ChildOutcome::End::Exited;
    outcome.exit_code = WEXITSTATUS(status);
  }
  return outcome;
}

void apply_child_limits_from_environment() {
  const char* text = std::getenv(kLimitsVariable);
  if (text == nullptr) return;
  unsigned long long address_space_bytes = 0;
  unsigned cpu_s = 0;
  if (std::sscanf(text, "%llu,%u", &address_space_bytes, &cpu_s) == 2) {
    apply_limits(0, address_space_bytes, cpu_s);
  }
  ::unsetenv(kLimitsVariable);  // not for the child's own children
}

std::string describe_child_failure(const ChildOutcome& outcome, const ChildLimits& limits,
                                   const std::string& who) {
  auto seconds = [](double s) {
    char text[32];
    std::snprintf(text, sizeof(text), "%g", s);
    return std::string(text);
  };
  switch (outcome.end) {
    case ChildOutcome::End::NotStarted:
      return who + " could not be started: " + outcome.start_error;
    case ChildOutcome::End::TimedOut:
      return who + " took longer than " + seconds(limits.wall_timeout_s) + " s";
    case ChildOutcome::End::Signalled:
      if (outcome.signal == SIGXCPU || (outcome.signal == SIGKILL && limits.cpu_s > 0 &&
                                        outcome.wall_s >= double(limits.cpu_s))) {
        return who + " used more than " + std::to_string(limits.cpu_s) + " s of CPU";
      }
      return who + " crashed (signal " + std::to_string(outcome.signal) + ")";
    case ChildOutcome::End::Exited:
      break;
  }
  if (outcome.exit_code == kChildOutOfMemoryStatus) {
    return who + " ran out of memory (its limit is " +
           std::to_string(limits.address_space_bytes >> 20) + " MiB)";
  }
  return who + " exited with status " + std::to_string(outcome.exit_code);
}

}  // namespace hatchlight::util
