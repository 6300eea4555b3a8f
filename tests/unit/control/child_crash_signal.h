#pragma once
// The signal a test child that dereferences null dies of: SIGSEGV, except in the sanitizer
// build, where AddressSanitizer catches it, reports it and aborts (ASAN_OPTIONS
// abort_on_error=1 in .ci/run).
#include <csignal>
#include <string>

namespace hatchlight::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr int kChildCrashSignal = SIGABRT;
#else
inline constexpr int kChildCrashSignal = SIGSEGV;
#endif

// "the importer crashed (signal 11)", with the signal above.
inline std::string importer_crash_message() {
  return "the importer crashed (signal " + std::to_string(kChildCrashSignal) + ")";
}

}  // namespace hatchlight::testing
