#include "control/util/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "control/util/unique_fd.h"

namespace hatchlight::util {

namespace {

// What a path is when it is not a regular file, as the error names it; nullptr for a file.
const char* kind_of(mode_t mode) {
  if (S_ISREG(mode)) return nullptr;
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

SourceError file_error(const std::string& path, std::string message) {
  return SourceError{path, 0, "", std::move(message)};
}

SourceError not_a_file(const std::string& path, const char* kind) {
  return file_error(path, std::string("is ") + kind + ", not a file");
}

SourceError too_big(const std::string& path, const std::string& size, std::size_t max_bytes,
                    std::string_view what) {
  return file_error(path,
                    size + "; at most " + describe_size(max_bytes) + " for " + std::string(what));
}

}  // namespace

std::string describe_size(unsigned long long bytes) {
  constexpr unsigned long long kBytesPerMb = 1'000'000;
  if (bytes < kBytesPerMb) return std::to_string(bytes) + " bytes";
  // Whole megabytes from 10 MB up, tenths below; rounded up, so a file just over a cap never
  // reads as the cap itself.
  if (bytes >= 10 * kBytesPerMb) {
    return std::to_string((bytes + kBytesPerMb - 1) / kBytesPerMb) + " MB";
  }
  const unsigned long long tenths = (bytes * 10 + kBytesPerMb - 1) / kBytesPerMb;
  return std::to_string(tenths / 10) + (tenths % 10 != 0 ? "." + std::to_string(tenths % 10) : "") +
         " MB";
}

control::Result<std::string, SourceError> read_input_file(const std::string& path,
                                                          std::size_t max_bytes,
                                                          std::string_view what) {
  // O_NONBLOCK: opening a FIFO with no writer must not hang the reader (a socket fails with
  // ENXIO and is named by stat below).
  const control::UniqueFd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC));
  if (!fd.valid()) {
    const int open_errno = errno;
    struct stat info {};
    if (::stat(path.c_str(), &info) == 0) {
      if (const char* kind = kind_of(info.st_mode)) return not_a_file(path, kind);
    }
    return file_error(path, std::strerror(open_errno));
  }
  struct stat info {};
  if (::fstat(fd.get(), &info) != 0) return file_error(path, std::strerror(errno));
  if (const char* kind = kind_of(info.st_mode)) return not_a_file(path, kind);
  if (static_cast<unsigned long long>(info.st_size) > max_bytes) {
    return too_big(path, describe_size(info.st_size), max_bytes, what);
  }

  // Never more than the cap, even if the file grows while it is read: one byte past it is
  // enough to know.
  std::string text(static_cast<std::size_t>(info.st_size), '\0');
  std::size_t size = 0;
  while (true) {
    if (size == text.size()) {
      if (size > max_bytes)
        return too_big(path, "over " + describe_size(max_bytes), max_bytes, what);
      text.resize(std::min(max_bytes + 1, std::max<std::size_t>(size * 2, 4096)));
    }
    const ssize_t got = ::read(fd.get(), text.data() + size, text.size() - size);
    if (got < 0) {
      if (errno == EINTR) continue;
      return file_error(path, std::strerror(errno));
    }
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
  }
  text.resize(size);
  return text;
}

}  // namespace hatchlight::util
