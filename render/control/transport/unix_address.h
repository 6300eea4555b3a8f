#pragma once
// sockaddr_un for a filesystem path, refusing paths that do not fit rather than truncating.
#include <string>
#include <sys/un.h>

#include "control/util/result.h"

namespace hatchlight::control {

Result<sockaddr_un> unix_address(const std::string& path);

}  // namespace hatchlight::control
