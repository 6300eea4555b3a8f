#include "control/transport/socket_path.h"

#include <cstdlib>

namespace hatchlight::control {

std::string default_socket_path() {
  const char* from_env = std::getenv("HATCHLIGHT_SOCKET");
  if (from_env && *from_env) return from_env;
  return "/run/hatchlight/control.sock";
}

}  // namespace hatchlight::control
