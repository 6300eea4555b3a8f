#include "shadows/technique_registry.h"

#include "shadows/shadow_map_technique.h"

namespace hatchlight::shadows {

const std::vector<std::string_view>& technique_names() {
  static const std::vector<std::string_view> names = {"map", "pcf"};
  return names;
}

std::unique_ptr<ShadowTechnique> create_technique(std::string_view name) {
  if (name == "map") return std::make_unique<ShadowMapTechnique>(ShadowMapOptions{.filtered = false});
  if (name == "pcf") return std::make_unique<ShadowMapTechnique>(ShadowMapOptions{.filtered = true});
  return nullptr;
}

}  // namespace hatchlight::shadows
