// The replay-gpio command end to end: a trace file in, exact text out.
#include "gpio/replay_gpio_command.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace hatchlight::gpio {
namespace {

struct CommandRun {
  int exit_code = 0;
  std::string out;
  std::string err;
};

CommandRun run_replay(const std::string& trace_text,
                      const std::vector<std::string>& extra_args = {}) {
  const auto path =
      std::filesystem::temp_directory_path() /
      ("replay-gpio-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".trace");
  std::ofstream(path) << trace_text;
  CLI::App app("test");
  add_replay_gpio_command(app);
  std::vector<std::string> args = {"inputd", "replay-gpio", path.string()};
  args.insert(args.end(), extra_args.begin(), extra_args.end());
  std::vector<const char*> argv;
  for (const auto& arg : args) argv.push_back(arg.c_str());

  CommandRun run;
  std::ostringstream out;
  std::ostringstream err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::Error& error) {
    run.exit_code = error.get_exit_code();
  }
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  std::filesystem::remove(path);
  run.out = out.str();
  run.err = err.str();
  return run;
}

// One detent forward, then one back, with A bouncing at the start.
const char* const kTwoDetents =
    "# forward\n"
    "1000 A falling\n"
    "1200 A rising   # bounce\n"
    "1300 A falling\n"
    "2000 B falling\n"
    "3000 A rising\n"
    "4000 B rising\n"
    "# back\n"
    "10000 B falling\n"
    "11000 A falling\n"
    "12000 B rising\n"
    "13000 A rising\n";

TEST(ReplayGpioCommand, PrintsOneLinePerStepThenTheTotal) {
  const CommandRun run = run_replay(kTwoDetents);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "4000 +1\n13000 -1\ntotal 0\n");
}

TEST(ReplayGpioCommand, StepsPerDetentOption) {
  const CommandRun run = run_replay(kTwoDetents, {"--steps-per-detent", "2"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "2000 +1\n4000 +1\n11000 -1\n13000 -1\ntotal 0\n");
}

TEST(ReplayGpioCommand, EmptyTraceHasTotalZero) {
  EXPECT_EQ(run_replay("# nothing\n").out, "total 0\n");
}

TEST(ReplayGpioCommand, MalformedLineExits2WithNothingOnStdout) {
  const CommandRun run = run_replay("1000 A falling\n2000 B sideways\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find(".trace:2: edge:"), std::string::npos) << run.err;
}

TEST(ReplayGpioCommand, AFarTimestampOnALinesLastEdgeLosesNoStep) {
  // A's rising edge is stamped far ahead of B's that follows it in the file: decoded by time
  // alone the detent would read as a turn back and forth.
  const CommandRun run =
      run_replay("1000 A falling\n2000 B falling\n999999999999 A rising\n4000 B rising\n");
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "4000 +1\ntotal 1\n");
}

TEST(ReplayGpioCommand, BackwardsTimeOnALineExits2NamingTheLine) {
  const CommandRun run = run_replay(
      "1000 A falling\n2000 B falling\n999999 A rising\n"
      "4000 B rising\n5000 A falling\n");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_NE(run.err.find(".trace:5: t_ns: 5000 is earlier than the A edge before it (line 3"),
            std::string::npos)
      << run.err;
}

TEST(ReplayGpioCommand, ADirectoryOrDeviceExits2NamingItsKind) {
  CLI::App app("test");
  add_replay_gpio_command(app);
  for (const auto& [path, kind] : {std::pair<std::string, std::string>{"/tmp", "a directory"},
                                   {"/dev/null", "a character device"}}) {
    std::ostringstream err;
    auto* old_err = std::cerr.rdbuf(err.rdbuf());
    int exit_code = 0;
    const std::vector<const char*> argv = {"inputd", "replay-gpio", path.c_str()};
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
    } catch (const CLI::Error& error) {
      exit_code = error.get_exit_code();
    }
    std::cerr.rdbuf(old_err);
    EXPECT_EQ(exit_code, 2) << path;
    EXPECT_EQ(err.str(), "replay-gpio: " + path + ": is " + kind + ", not a file\n");
  }
}

TEST(ReplayGpioCommand, RejectsUnsupportedStepsPerDetent) {
  const CommandRun run = run_replay(kTwoDetents, {"--steps-per-detent", "3"});
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.out, "");
}

}  // namespace
}  // namespace hatchlight::gpio
