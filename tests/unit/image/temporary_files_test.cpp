// A program ended by SIGTERM or SIGINT while it writes files atomically leaves no PATH.tmp-PID.
#include "image/temporary_files.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <thread>
#include <vector>

#include "image/image_files.h"

namespace hatchlight::image {
namespace {

namespace fs = std::filesystem;

// Files in `dir` whose name holds ".tmp-".
std::vector<std::string> temporaries_in(const fs::path& dir) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) {
      found.push_back(entry.path().string());
    }
  }
  return found;
}

// A child that writes 8 MB frames without end (most of its time inside a write, so a signal
// almost always lands between creating a temporary file and renaming it), killed by `signal`.
void kill_a_writer_and_check(int signal_number, int delay_ms) {
  const fs::path dir = fs::temp_directory_path() / ("tmpfiles-test-" + std::to_string(::getpid()) +
                                                    "-" + std::to_string(delay_ms));
  fs::create_directories(dir);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    remove_temporary_files_on_signal();
    const std::vector<uint8_t> frame(8'000'000, 0x5a);
    for (int i = 0;; i = (i + 1) % 4) {
      write_file_atomically((dir / ("frame-" + std::to_string(i) + ".png")).string(), frame);
    }
  }
  // Once a frame has been renamed into place the child is in its loop.
  while (!fs::exists(dir / "frame-0.png"))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  ASSERT_EQ(::kill(child, signal_number), 0);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number)
      << "the signal still ends the program, status " << status;
  EXPECT_EQ(temporaries_in(dir), std::vector<std::string>{})
      << "killed after " << delay_ms << " ms";
  fs::remove_all(dir);
}

TEST(TemporaryFiles, SigtermWhileWritingLeavesNoTemporaryFile) {
  for (const int delay_ms : {0, 3, 7, 12, 20}) kill_a_writer_and_check(SIGTERM, delay_ms);
}

TEST(TemporaryFiles, SigintWhileWritingLeavesNoTemporaryFile) {
  for (const int delay_ms : {1, 9}) kill_a_writer_and_check(SIGINT, delay_ms);
}

TEST(TemporaryFiles, AnIgnoredSignalStaysIgnored) {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  struct sigaction before {};
  ASSERT_EQ(::sigaction(SIGINT, &ignore, &before), 0);
  remove_temporary_files_on_signal();
  struct sigaction now {};
  ::sigaction(SIGINT, nullptr, &now);
  EXPECT_EQ(now.sa_handler, SIG_IGN);
  ::sigaction(SIGINT, &before, nullptr);
}

}  // namespace
}  // namespace hatchlight::image
