#include "shadows/technique_registry.h"

#include <utility>

#include "shadows/area_light_technique.h"
#include "shadows/pcss_technique.h"
#include "shadows/planar_technique.h"
#include "shadows/shadow_map_technique.h"
#include "shadows/shadow_volume_technique.h"
#include "shadows/unshadowed_technique.h"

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
  if (name == "none") return std::make_unique<UnshadowedTechnique>();
  return nullptr;
}

std::string_view simpler_technique(std::string_view name) {
  // Each step gives up one thing: the area light's sampling, contact hardening, filtering, a
  // shadow map (planar shadows need only the stencil), then shadows altogether.
  static constexpr std::pair<std::string_view, std::string_view> kSimpler[] = {
      {"area", "pcss"}, {"pcss", "pcf"}, {"pcf", "map"}, {"map", "planar"},
      {"volume", "map"}, {"planar", "none"}};
  for (const auto& [from, to] : kSimpler) {
    if (from == name) return to;
  }
  return name == "none" ? "none" : "pcf";  // a name this build lacks: the default
}

}  // namespace hatchlight::shadows
