// `hatchlight ctl` against a real server: printed replies, exit codes, atomic screenshot files.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "app/ctl_command.h"
#include "control/transport/client.h"
#include "socket_test_support.h"

namespace hatchlight::app {
namespace {

using control::testing_support::FakeRenderer;
using control::testing_support::serve_once;
using control::testing_support::TempDir;

struct CtlRun {
  int exit_code = 0;
  std::string out;
  std::string err;
};

// Runs `hatchlight ctl --socket PATH ARGS...` on a thread while serving, as the renderer would.
CtlRun run_ctl(control::ControlServer* server, FakeRenderer& renderer, const std::string& socket,
               std::vector<std::string> args) {
  auto work = std::async(std::launch::async, [&] {
    CLI::App app{"hatchlight"};
    add_ctl_command(app);
    std::vector<std::string> argv = {"ctl", "--socket", socket};
    argv.insert(argv.end(), args.begin(), args.end());
    std::reverse(argv.begin(), argv.end());  // CLI11 takes them reversed
    try {
      app.parse(argv);
      return 0;
    } catch (const CLI::ParseError& error) {
      return error.get_exit_code();
    }
  });
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  while (work.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    if (!server) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    serve_once(*server, renderer);
    // The "next frame" is drawn at once: answer deferred screenshots with a tiny PNG.
    for (auto [client, seq] : renderer.pending_screenshots) {
      const std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 1, 2, 3};
      server->send_png(client, seq, png);
    }
    renderer.pending_screenshots.clear();
  }
  const int code = work.get();
  std::string out = testing::internal::GetCapturedStdout();
  return {code, std::move(out), testing::internal::GetCapturedStderr()};
}

class CtlCommandTest : public testing::Test {
 protected:
  TempDir dir;
  std::string socket = dir.file("control.sock");
  control::ControlServer server{{.socket_path = socket}};
  FakeRenderer renderer;
};

TEST_F(CtlCommandTest, SetAndGetPrintValues) {
  EXPECT_EQ(
      run_ctl(&server, renderer, socket, {"set", "light.azimuth=35", "technique=map"}).exit_code,
      0);
  CtlRun get = run_ctl(&server, renderer, socket, {"get", "light.azimuth", "technique"});
  EXPECT_EQ(get.exit_code, 0);
  EXPECT_EQ(get.out, "light.azimuth=35\ntechnique=map\n");
}

TEST_F(CtlCommandTest, ErrorReplyExitsOne) {
  EXPECT_EQ(run_ctl(&server, renderer, socket, {"set", "light.azimuth=400"}).exit_code, 1);
  EXPECT_EQ(run_ctl(&server, renderer, socket, {"get", "no.such.key"}).exit_code, 1);
  EXPECT_EQ(renderer.state.change_count(), 0u);
}

TEST_F(CtlCommandTest, StatusJsonIsOneObjectWithNumbersAsNumbers) {
  ASSERT_EQ(run_ctl(&server, renderer, socket, {"set", "light.azimuth=35"}).exit_code, 0);
  const CtlRun run = run_ctl(&server, renderer, socket, {"status", "--json"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, "{\"changes\":1}\n");
}

TEST_F(CtlCommandTest, NoServerExitsTwo) {
  EXPECT_EQ(run_ctl(nullptr, renderer, dir.file("absent.sock"), {"status"}).exit_code, 2);
}

TEST_F(CtlCommandTest, ARefusalIsPrintedWithItsFieldAndExitsOne) {
  const std::string full_socket = dir.file("full.sock");
  control::ControlServer full{{.socket_path = full_socket, .max_clients = 1}};
  control::ControlClient holder(full_socket);  // takes the one slot and keeps it
  ASSERT_TRUE(holder.connect().ok());
  for (int i = 0; i < 100 && full.client_count() == 0; ++i) serve_once(full, renderer);
  ASSERT_EQ(full.client_count(), 1u);
  const CtlRun run = run_ctl(&full, renderer, full_socket, {"status"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out.find("changes="), std::string::npos);  // no status printed
  EXPECT_TRUE(
      run.err.ends_with("hatchlight ctl: the renderer refused: clients: too many clients (1)\n"))
      << run.err;
}

TEST_F(CtlCommandTest, ScreenshotIsWrittenWholeWithNoTempFileLeft) {
  const std::string out = dir.file("shot.png");
  EXPECT_EQ(run_ctl(&server, renderer, socket, {"screenshot", out}).exit_code, 0);
  std::ifstream in(out, std::ios::binary);
  const std::vector<char> bytes{std::istreambuf_iterator<char>(in), {}};
  EXPECT_EQ(bytes.size(), 11u);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.file("")))
    ++files;
  EXPECT_EQ(files, 2);  // control.sock and shot.png
}

}  // namespace
}  // namespace hatchlight::app
