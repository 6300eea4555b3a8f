// util::run_child_process: a child that crashes, hangs, spins, allocates past its limit or
// floods its stderr ends with a named outcome, and the caller is never harmed.
#include "control/util/child_process.h"

#include <csignal>
#include <cstdlib>
#include <string>

#include <fcntl.h>
#include <gtest/gtest.h>

#include "child_crash_signal.h"

namespace hatchlight::util {
namespace {

ChildOutcome run_helper(const char* mode, const ChildLimits& limits) {
  ::setenv("HATCHLIGHT_TEST_CHILD", mode, 1);
  ChildOutcome outcome = run_child_process({CHILD_PROCESS_HELPER}, limits);
  ::unsetenv("HATCHLIGHT_TEST_CHILD");
  return outcome;
}

ChildLimits quick_limits() {
  ChildLimits limits;
  limits.wall_timeout_s = 0.5;
  limits.cpu_s = 0;
  return limits;
}

TEST(ChildProcess, ACrashIsNamedWithItsSignal) {
  const ChildOutcome outcome = run_helper("crash", quick_limits());
  ASSERT_EQ(outcome.end, ChildOutcome::End::Signalled);
  EXPECT_EQ(outcome.signal, testing::kChildCrashSignal);
  EXPECT_EQ(describe_child_failure(outcome, quick_limits(), "the importer"),
            testing::importer_crash_message());
}

TEST(ChildProcess, AHangIsKilledAtTheWallClockLimit) {
  const ChildOutcome outcome = run_helper("hang", quick_limits());
  ASSERT_EQ(outcome.end, ChildOutcome::End::TimedOut);
  EXPECT_EQ(describe_child_failure(outcome, quick_limits(), "the importer"),
            "the importer took longer than 0.5 s");
}

TEST(ChildProcess, ASpinEndsAtItsCpuLimit) {
  ChildLimits limits = quick_limits();
  limits.cpu_s = 1;
  limits.wall_timeout_s = 20.0;
  const ChildOutcome outcome = run_helper("spin", limits);
  ASSERT_EQ(outcome.end, ChildOutcome::End::Signalled);
  EXPECT_EQ(describe_child_failure(outcome, limits, "the importer"),
            "the importer used more than 1 s of CPU");
}

TEST(ChildProcess, AnAllocationPastTheAddressSpaceLimitFails) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "no RLIMIT_AS under a sanitizer";
#endif
  ChildLimits limits = quick_limits();
  limits.wall_timeout_s = 10.0;
  limits.address_space_bytes = std::uint64_t(1) << 30;
  const ChildOutcome outcome = run_helper("allocate", limits);
  ASSERT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.exit_code, kChildOutOfMemoryStatus);
  EXPECT_EQ(describe_child_failure(outcome, limits, "the importer"),
            "the importer ran out of memory (its limit is 1024 MiB)");
}

TEST(ChildProcess, StderrIsCapturedAndBounded) {
  ChildLimits limits = quick_limits();
  limits.wall_timeout_s = 10.0;
  const ChildOutcome flood = run_helper("flood", limits);
  ASSERT_EQ(flood.end, ChildOutcome::End::Exited);
  EXPECT_EQ(flood.exit_code, 1);
  EXPECT_EQ(flood.stderr_text.size(), limits.max_stderr_bytes);
  const ChildOutcome fail = run_helper("fail", limits);
  EXPECT_NE(fail.stderr_text.find("import-model: nothing to draw"), std::string::npos);
}

TEST(ChildProcess, TheChildGetsNullStdinAndNoneOfTheParentsDescriptors) {
  // A descriptor the parent holds open without O_CLOEXEC, as a careless library might.
  const int leaked = ::open("/dev/null", O_RDONLY);
  ASSERT_GE(leaked, 3);
  ChildLimits limits = quick_limits();
  limits.wall_timeout_s = 10.0;
  const ChildOutcome outcome = run_helper("ok", limits);
  ::close(leaked);
  ASSERT_EQ(outcome.end, ChildOutcome::End::Exited);
  EXPECT_EQ(outcome.exit_code, 0);
  EXPECT_EQ(outcome.stderr_text, "stdin empty, fd 3 closed\n");
}

TEST(ChildProcess, AMissingProgramIsNamed) {
  const ChildOutcome outcome = run_child_process({"/nonexistent/hatchlight"}, quick_limits());
  EXPECT_EQ(outcome.end, ChildOutcome::End::NotStarted);
  EXPECT_NE(describe_child_failure(outcome, quick_limits(), "the importer")
                .find("the importer could not be started"),
            std::string::npos);
}

}  // namespace
}  // namespace hatchlight::util
