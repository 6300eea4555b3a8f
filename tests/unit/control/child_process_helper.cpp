// A child for child_process_test and model_import_isolation_test: misbehaves as
// $HATCHLIGHT_TEST_CHILD says (crash, hang, spin, allocate, truncated, flood, fail, ok). In
// `truncated` mode it writes a cut-off model cache file to the argument after --out, as a
// broken importer might.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <new>
#include <string>

#include <fcntl.h>
#include <unistd.h>

#include "control/util/child_process.h"

int main(int argc, char** argv) {
  hatchlight::util::apply_child_limits_from_environment();
  const char* mode_text = std::getenv("HATCHLIGHT_TEST_CHILD");
  const std::string mode = mode_text ? mode_text : "ok";
  if (mode == "crash") std::raise(SIGSEGV);
  if (mode == "hang") {
    while (true) ::pause();
  }
  if (mode == "spin") {
    volatile unsigned long n = 0;
    while (true) n = n + 1;
  }
  if (mode == "allocate") {
    try {
      // 3 GiB, untouched: only an address-space limit refuses it.
      char* volatile block = new char[std::size_t(3) << 30];
      block[0] = 1;
      delete[] block;
    } catch (const std::bad_alloc&) {
      return hatchlight::util::kChildOutOfMemoryStatus;
    }
    return 0;
  }
  if (mode == "truncated") {
    for (int i = 1; i + 1 < argc; ++i) {
      if (std::strcmp(argv[i], "--out") == 0) std::ofstream(argv[i + 1]) << "HLMODEL\n\x01";
    }
    return 0;
  }
  if (mode == "flood") {
    const std::string line(1000, 'x');
    for (int i = 0; i < 1000; ++i) std::fprintf(stderr, "%s\n", line.c_str());
    return 1;
  }
  if (mode == "fail") {
    std::fprintf(stderr, "some log line\nimport-model: nothing to draw: no triangles\n");
    return 1;
  }
  // ok: its descriptors as run_child_process promises.
  const bool stdin_null = ::isatty(0) == 0 && std::fgetc(stdin) == EOF;
  const bool others_closed = ::fcntl(3, F_GETFD) == -1;
  std::fprintf(stderr, "stdin %s, fd 3 %s\n", stdin_null ? "empty" : "readable",
               others_closed ? "closed" : "open");
  return 0;
}
