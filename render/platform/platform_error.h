#pragma once
// Why a display could not be opened or chosen; the message is for the user.
#include <stdexcept>

namespace hatchlight::platform {

class PlatformError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hatchlight::platform
