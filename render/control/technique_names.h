#pragma once
// The shadow techniques the `technique` control names, in its cycling order: one table that
// the vocabulary, the technique registry and the bench read, so a technique is named and
// placed in exactly one place.
#include <array>
#include <span>
#include <string_view>

namespace hatchlight::control {

inline constexpr std::string_view kPlanarTechnique = "planar";
inline constexpr std::string_view kVolumeTechnique = "volume";
inline constexpr std::string_view kMapTechnique = "map";
inline constexpr std::string_view kPcfTechnique = "pcf";
inline constexpr std::string_view kPcssTechnique = "pcss";
inline constexpr std::string_view kAreaTechnique = "area";
// Not a technique of its own: the one the bench chose for the scene, device and light.
inline constexpr std::string_view kAutoTechnique = "auto";

inline constexpr std::array kTechniqueNames = {kPlanarTechnique, kVolumeTechnique, kMapTechnique,
                                               kPcfTechnique,    kPcssTechnique,   kAreaTechnique,
                                               kAutoTechnique};
static_assert(kTechniqueNames.back() == kAutoTechnique);

// The techniques that draw a visibility: every name but the last, auto.
inline constexpr std::span<const std::string_view, kTechniqueNames.size() - 1>
    kDrawingTechniqueNames = std::span(kTechniqueNames).first<kTechniqueNames.size() - 1>();

}  // namespace hatchlight::control
