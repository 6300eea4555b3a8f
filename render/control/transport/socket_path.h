#pragma once
#include <string>

namespace hatchlight::control {

// $HATCHLIGHT_SOCKET when set and non-empty, else /run/hatchlight/control.sock.
std::string default_socket_path();

}  // namespace hatchlight::control
