#pragma once
// What the shadow techniques are asked for each frame, typed and in their units. The frame
// resolves them from the controls once a frame (frame/frame_settings.h); a technique reads
// its own part and never a control key. Taps and samples are as asked: a technique clamps
// them to what it can do.

namespace hatchlight::shadows {

struct ShadowMapSettings {
  int map_size_texels = 0;  // width and height of each map a technique draws
};

struct PcfSettings {
  int taps = 0;
};

// How the shadow volume counts: z-pass or z-fail chosen per caster, or forced.
enum class VolumeCounting { Auto, ZPass, ZFail };

struct ShadowVolumeSettings {
  VolumeCounting counting = VolumeCounting::Auto;
};

struct PcssSettings {
  int blocker_taps = 0;
  int filter_taps = 0;
  float light_radius_m = 0.0f;
  float light_distance_m = 0.0f;  // a directional light's: its radius subtends radius / distance
};

struct AreaLightSettings {
  int samples = 0;  // point samples on the light, one shadow map each
  float light_radius_m = 0.0f;
  float light_distance_m = 0.0f;
};

struct ShadowSettings {
  ShadowMapSettings map;
  PcfSettings pcf;
  ShadowVolumeSettings volume;
  PcssSettings pcss;
  AreaLightSettings area;
};

}  // namespace hatchlight::shadows
