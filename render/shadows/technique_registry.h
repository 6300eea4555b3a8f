#pragma once
// The one place that knows every technique by name; techniques never know each other.
#include <memory>
#include <string_view>
#include <vector>

#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

// The techniques this build has, by name.
const std::vector<std::string_view>& technique_names();

// nullptr when this build has no technique of that name.
std::unique_ptr<ShadowTechnique> create_technique(std::string_view name);

}  // namespace hatchlight::shadows
