#include "control/transport/unix_address.h"

#include <cstring>

#include <sys/socket.h>

namespace hatchlight::control {

Result<sockaddr_un> unix_address(const std::string& path) {
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  if (path.empty()) return Error{"socket", "empty socket path"};
  if (path.size() >= sizeof address.sun_path) {
    return Error{"socket", "socket path longer than " +
                               std::to_string(sizeof address.sun_path - 1) + " bytes: " + path};
  }
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  return address;
}

}  // namespace hatchlight::control
