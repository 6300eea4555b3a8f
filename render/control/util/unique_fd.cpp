#include "control/util/unique_fd.h"

#include <unistd.h>

namespace hatchlight::control {

void UniqueFd::reset(int fd) {
  if (fd_ >= 0) ::close(fd_);
  fd_ = fd;
}

}  // namespace hatchlight::control
