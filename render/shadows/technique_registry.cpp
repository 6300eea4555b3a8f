#include "shadows/technique_registry.h"

#include <utility>

#include "control/technique_names.h"
#include "shadows/area_light_technique.h"
#include "shadows/pcss_technique.h"
#include "shadows/planar_technique.h"
#include "shadows/shadow_map_technique.h"
#include "shadows/shadow_volume_technique.h"
#include "shadows/unshadowed_technique.h"

namespace hatchlight::shadows {

const std::vector<std::string_view>& technique_names() {
  static const std::vector<std::string_view> names(control::kDrawingTechniqueNames.begin(),
                                                   control::kDrawingTechniqueNames.end());
  return names;
}

std::unique_ptr<ShadowTechnique> create_technique(std::string_view name) {
  if (name == control::kPlanarTechnique) return std::make_unique<PlanarTechnique>();
  if (name == control::kVolumeTechnique) return std::make_unique<ShadowVolumeTechnique>();
  if (name == control::kMapTechnique) {
    return std::make_unique<ShadowMapTechnique>(ShadowMapOptions{.filtered = false});
  }
  if (name == control::kPcfTechnique) {
    return std::make_unique<ShadowMapTechnique>(ShadowMapOptions{.filtered = true});
  }
  if (name == control::kPcssTechnique) return std::make_unique<PcssTechnique>();
  if (name == control::kAreaTechnique) return std::make_unique<AreaLightTechnique>();
  if (name == "none") return std::make_unique<UnshadowedTechnique>();
  return nullptr;
}

std::string_view simpler_technique(std::string_view name) {
  // Each step gives up one thing: the area light's sampling, contact hardening, filtering, a
  // shadow map (planar shadows need only the stencil), then shadows altogether.
  static constexpr std::pair<std::string_view, std::string_view> kSimpler[] = {
      {control::kAreaTechnique, control::kPcssTechnique},
      {control::kPcssTechnique, control::kPcfTechnique},
      {control::kPcfTechnique, control::kMapTechnique},
      {control::kMapTechnique, control::kPlanarTechnique},
      {control::kVolumeTechnique, control::kMapTechnique},
      {control::kPlanarTechnique, "none"}};
  for (const auto& [from, to] : kSimpler) {
    if (from == name) return to;
  }
  return name == "none" ? "none" : control::kPcfTechnique;  // a name this build lacks: the default
}

}  // namespace hatchlight::shadows
