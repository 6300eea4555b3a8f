// Replays every file of a fuzz target's corpus directory (seeds and saved crash inputs)
// through its LLVMFuzzerTestOneInput, so the ordinary and sanitizer builds run them as tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

TEST(FuzzCorpus, EveryFileIsHandled) {
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(HATCHLIGHT_FUZZ_CORPUS)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                    std::istreambuf_iterator<char>());
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(LLVMFuzzerTestOneInput(bytes.data(), bytes.size()), 0);
    ++files;
  }
  EXPECT_GT(files, 0u) << "empty corpus " << HATCHLIGHT_FUZZ_CORPUS;
}
