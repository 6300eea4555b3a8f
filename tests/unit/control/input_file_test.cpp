// The one way config and data files are opened: the wrong kind of file and one over its cap are
// refused by name, before anything is read.
#include "control/util/input_file.h"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace hatchlight::util {
namespace {

class InputFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("input-file-test-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // The error's text, or "read N bytes" when the file was read.
  static std::string outcome(const std::string& path, std::size_t max_bytes = 1000) {
    const auto text = read_input_file(path, max_bytes, "a test file");
    return text ? "read " + std::to_string(text.value().size()) + " bytes"
                : text.error().describe();
  }

  std::filesystem::path dir_;
};

TEST_F(InputFileTest, ReadsAFileWhole) {
  const std::string path = write("ok.toml", "a = 1\n");
  const auto text = read_input_file(path, 100, "a test file");
  ASSERT_TRUE(text) << text.error().describe();
  EXPECT_EQ(text.value(), "a = 1\n");
  EXPECT_EQ(outcome(write("empty", "")), "read 0 bytes");
}

TEST_F(InputFileTest, RefusesADirectory) {
  EXPECT_EQ(outcome(dir_.string()), dir_.string() + ": is a directory, not a file");
}

TEST_F(InputFileTest, RefusesAFifoWithoutWaitingForAWriter) {
  const std::string path = (dir_ / "fifo").string();
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  EXPECT_EQ(outcome(path), path + ": is a FIFO, not a file");
}

TEST_F(InputFileTest, RefusesASocket) {
  const std::string path = (dir_ / "sock").string();
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof address.sun_path);
  path.copy(address.sun_path, path.size());
  ASSERT_EQ(::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
  EXPECT_EQ(outcome(path), path + ": is a socket, not a file");
  ::close(fd);
}

TEST_F(InputFileTest, RefusesADeviceNode) {
  EXPECT_EQ(outcome("/dev/zero"), "/dev/zero: is a character device, not a file");
}

TEST_F(InputFileTest, NamesAMissingOrUnreadableFile) {
  EXPECT_EQ(outcome((dir_ / "absent").string()),
            (dir_ / "absent").string() + ": No such file or directory");
  if (::geteuid() != 0) {  // root reads anything
    const std::string path = write("secret", "x");
    ::chmod(path.c_str(), 0);
    EXPECT_EQ(outcome(path), path + ": Permission denied");
  }
}

TEST_F(InputFileTest, RefusesAFileOverItsCapWithTheNumbers) {
  EXPECT_EQ(outcome(write("at-cap", std::string(1000, 'x'))), "read 1000 bytes");
  const std::string big = write("big", std::string(1001, 'x'));
  EXPECT_EQ(outcome(big), big + ": 1001 bytes; at most 1000 bytes for a test file");
  // A sparse 301 MB file: refused from its size alone, nothing read.
  const std::string huge = (dir_ / "huge").string();
  std::filesystem::resize_file(write("huge", ""), 300'500'000);
  EXPECT_EQ(outcome(huge, 16'000'000), huge + ": 301 MB; at most 16 MB for a test file");
}

TEST_F(InputFileTest, ReadsAtMostTheCapOfAFileWhoseSizeIsNotKnown) {
  // /proc files say size 0; the cap still holds while reading.
  EXPECT_NE(outcome("/proc/self/maps", 10).find(": over 10 bytes; at most 10 bytes"),
            std::string::npos);
  EXPECT_EQ(outcome("/proc/self/maps", 10'000'000).substr(0, 5), "read ");
}

TEST(DescribeSize, WritesBytesTenthsOrWholeMegabytesRoundedUp) {
  EXPECT_EQ(describe_size(900), "900 bytes");
  EXPECT_EQ(describe_size(1'000'000), "1 MB");
  EXPECT_EQ(describe_size(1'500'000), "1.5 MB");
  EXPECT_EQ(describe_size(1'000'001), "1.1 MB");
  EXPECT_EQ(describe_size(16'000'000), "16 MB");
  EXPECT_EQ(describe_size(300'000'001), "301 MB");
}

}  // namespace
}  // namespace hatchlight::util
