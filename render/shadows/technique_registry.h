#pragma once
// The one place that knows every technique by name; techniques never know each other.
#include <memory>
#include <string_view>

#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

// nullptr when this build has no technique of that name.
std::unique_ptr<ShadowTechnique> create_technique(std::string_view name);

}  // namespace hatchlight::shadows
