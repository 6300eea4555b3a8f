#version 300 es
// What the hatching reads at each surface pixel for a still camera, sampled once while the
// camera and style are still (npr/hatch_ink_cache.h; layout in ink_cache_layout.glsl): both of
// the tonal art map's layers (tones 0-3 and 3-paper) at the light hatch's coordinates and at
// the shadow hatch's, seams blended, each texel packed unorm8 x4; the normal; OUTLINE 1: the
// outline mask. What the tone picks from them changes with the light; these do not, so a
// moving light's hatching needs one integer fetch instead of two to four trilinear ones, the
// G-buffer and the mask.
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"
#include "tam_ink.glsl"
#include "ink_cache_layout.glsl"

#if OUTLINE
uniform mediump sampler2D u_outline_edges;  // npr/outline_pass.h, 0 or 1
#endif

layout(location = 0) out highp uvec4 o_cached;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  highp uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  float lod = float(texel.w & 0xFFu) * (1.0 / kLodSteps);
  highp vec2 light_uv = unpackUnorm2x16(texel.x) * kHatchCoordinatePeriodTiles;
  highp vec2 shadow_uv = unpackUnorm2x16(texel.y) * kHatchCoordinatePeriodTiles;
  highp uint normal_bits = texel.z;
#if OUTLINE
  if (texelFetch(u_outline_edges, pixel, 0).r > 0.5) normal_bits = kInkCacheOutline;
#endif
  o_cached = ink_cache_pack(tam_pack_texel(tam_texel(light_uv, 0.0, lod)),
                            tam_pack_texel(tam_texel(light_uv, 1.0, lod)),
                            tam_pack_texel(tam_texel(shadow_uv, 0.0, lod)),
                            tam_pack_texel(tam_texel(shadow_uv, 1.0, lod)), normal_bits);
}
