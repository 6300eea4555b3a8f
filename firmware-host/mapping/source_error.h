#pragma once
// The daemon's files report their errors as util::SourceError, the error of the one TOML reader
// (control/util/source_error.h); the daemon knows it by its old name.
#include "control/util/source_error.h"

namespace hatchlight::mapping {

using util::SourceError;

}  // namespace hatchlight::mapping
