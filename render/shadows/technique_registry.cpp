#include "shadows/technique_registry.h"

#include "shadows/area_light_technique.h"
#include "shadows/pcss_technique.h"
#include "shadows/planar_technique.h"
#include "shadows/shadow_map_technique.h"
#include "shadows/shadow_volume_technique.h"

namespace hatchlight::shadows {

const std::vector<std::string_view>& technique_names() {
  static const std::vector<std::string_view> names = {"planar", "volume", "map", "pcf", "pcss", "area"};
  return names;
}

std::unique_ptr<ShadowTechnique> create_technique(std::string_view name) {
  if (name == "planar") return std::make_unique<PlanarTechnique>();
  if (name == "volume") return std::make_unique<ShadowVolumeTechnique>();
  if (name == "map") return std::make_unique<ShadowMapTechnique>(ShadowMapOptions{.filtered = false});
  if (name == "pcf") return std::make_unique<ShadowMapTechnique>(ShadowMapOptions{.filtered = true});
  if (name == "pcss") return std::make_unique<PcssTechnique>();
  if (name == "area") return std::make_unique<AreaLightTechnique>();
  return nullptr;
}

}  // namespace hatchlight::shadows
