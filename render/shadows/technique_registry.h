#pragma once
// The one place that knows every technique by name; techniques never know each other.
#include <memory>
#include <string_view>
#include <vector>

#include "shadows/shadow_technique.h"

namespace hatchlight::shadows {

// The techniques this build has, by name.
const std::vector<std::string_view>& technique_names();

// nullptr when this build has no technique of that name; "none" is the unshadowed last resort.
// Throws gl::ShaderError when its shaders do not build.
std::unique_ptr<ShadowTechnique> create_technique(std::string_view name);

// What to show instead when `name` cannot be built or is not in this build: the next simpler
// technique (area → pcss → pcf → map → planar → none, volume → map), ending at "none".
std::string_view simpler_technique(std::string_view name);

}  // namespace hatchlight::shadows
