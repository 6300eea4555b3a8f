#include "image/temporary_files.h"

#include <limits.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>

namespace hatchlight::image {

namespace {

// Files written at the same moment: the render loop's frame and its aux images, or the kiosk's
// recording; 8 leaves room. A ninth is written as before, without the clean-up.
constexpr int kMaxPendingFiles = 8;

// The handler reads these, so they are plain memory and lock-free atomics only.
struct Slot {
  std::atomic<bool> claimed{false};  // a writer owns the slot
  std::atomic<bool> armed{false};    // `path` is complete and may exist on disk
  char path[PATH_MAX];
};
static_assert(std::atomic<bool>::is_always_lock_free);
Slot slots[kMaxPendingFiles];

// Async-signal-safe: atomic loads, unlink(2), raise(3). SA_RESETHAND has put the default action
// back and the signal stays blocked until the handler returns, so the raised signal then ends
// the program.
extern "C" void remove_pending_then_reraise(int signal_number) {
  for (Slot& slot : slots) {
    if (slot.armed.load()) ::unlink(slot.path);
  }
  ::raise(signal_number);
}

}  // namespace

void remove_temporary_files_on_signal() {
  for (const int signal_number : {SIGINT, SIGTERM}) {
    struct sigaction current {};
    if (::sigaction(signal_number, nullptr, &current) != 0 || current.sa_handler != SIG_DFL) {
      continue;
    }
    struct sigaction action {};
    action.sa_handler = remove_pending_then_reraise;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESETHAND;
    ::sigaction(signal_number, &action, nullptr);
  }
}

PendingTemporaryFile::PendingTemporaryFile(const std::string& path) {
  if (path.size() >= PATH_MAX) return;
  for (int i = 0; i < kMaxPendingFiles; ++i) {
    bool expected = false;
    if (!slots[i].claimed.compare_exchange_strong(expected, true)) continue;
    std::memcpy(slots[i].path, path.c_str(), path.size() + 1);
    slots[i].armed.store(true);
    slot_ = i;
    return;
  }
}

PendingTemporaryFile::~PendingTemporaryFile() {
  if (slot_ < 0) return;
  slots[slot_].armed.store(false);
  slots[slot_].claimed.store(false);
}

}  // namespace hatchlight::image
