#pragma once
// Files being written under a temporary name (PATH.tmp-PID, image_files.h) until they are
// renamed into place. A SIGINT or SIGTERM in between used to leave the temporary file behind.
//
// Why a handler rather than blocking the signals around each write: a blocked signal is blocked
// in the writing thread only, and the kernel hands a process-wide SIGTERM to any thread that
// does not block it; a handler runs whichever thread the signal lands on. It removes the files
// that are in flight and then lets the signal end the program as before (same exit status for
// shells and systemd). Programs that take these signals themselves (the kiosk reads them from a
// signalfd with them blocked) are unaffected: the handler only runs where the default action
// would have ended the program.
#include <string>

namespace hatchlight::image {

// Installs the SIGINT and SIGTERM handler, for each signal whose action is still the default
// (an ignored SIGINT stays ignored). Call once, early in main().
void remove_temporary_files_on_signal();

// While one is alive, its path is removed if SIGINT or SIGTERM ends the program.
class PendingTemporaryFile {
 public:
  explicit PendingTemporaryFile(const std::string& path);
  ~PendingTemporaryFile();
  PendingTemporaryFile(const PendingTemporaryFile&) = delete;
  PendingTemporaryFile& operator=(const PendingTemporaryFile&) = delete;

 private:
  int slot_ = -1;  // -1: not registered (every slot busy, or the path too long)
};

}  // namespace hatchlight::image
