#version 300 es
// Pen-and-ink shading over the G-buffer: tone from N.L drawn with the tonal art map along
// the surface; where the visibility says shadow, a second hatch crosses it.
// Ink layers combine as coverage, 1 - (1 - a)(1 - b), and the crossing layer is solved for
// the shadow's target tone, so the sum is the tone asked for (never a product of colours).
// Drawn only on surface pixels (stencil) inside the surfaces' screen bounds (scissor); the
// background is cleared to paper. DIRECTIONAL_LIGHT (0 point, 1 directional) is defined by
// the pass: llvmpipe runs both sides of every branch, so variants are compiled.
// TONE_TARGET 1: instead of ink, the tone asked for (1 - the total target coverage, 0 black
// ... 1 paper) as float bits in an R32UI target: `render --aux tone`, what the ink is measured
// against.
// ENVIRONMENT 1 (scenes with an [environment]): the probe's irradiance adds to the tone
// (environment.glsl); 0: that code is not compiled in, and the frame is as before.
// INK_CACHE 1 (a still camera, from its second frame on): the tonal art map's texels, the
// normal and the outline mask come from u_ink_cache (hatch_ink_cache.frag,
// ink_cache_layout.glsl), one integer fetch instead of the map's two to four, the G-buffer's
// and the mask's; the same picture to the bit (the map's texels are rounded to unorm8 either
// way).
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"
#if PROJECTOR
#include "projector.glsl"
#endif
#if ENVIRONMENT
#include "environment.glsl"
#endif
#include "tam_ink.glsl"
#if INK_CACHE
#include "ink_cache_layout.glsl"
#endif

uniform highp sampler2D u_visibility;
#if INK_CACHE
uniform highp usampler2D u_ink_cache;
#endif
#if OUTLINE
// The outline mask (outline_edges.frag, 0 or 1), laid here in the outline ink: one fetch (none
// with the cache, which holds it), not a blended pass of its own after this one.
#if !INK_CACHE
uniform mediump sampler2D u_outline_edges;
#endif
uniform vec3 u_outline_ink_srgb;
#endif
#if DIRECTIONAL_LIGHT
uniform vec3 u_to_light;               // unit, towards the light
#else
uniform highp vec3 u_light_position_m;
uniform vec3 u_spot_direction;         // unit, the spot's aim
// Spot cone: light = clamp((cos(angle from the aim) - x) * y, 0, 1), x = cos of the half
// angle, y = 1 / the cosine width of the soft edge. A point light: x = -2, y = 1 (always 1).
uniform vec2 u_spot_cone;
#endif
uniform float u_ambient_tone;
uniform float u_darkest_ink;
uniform float u_inverse_darkest_ink;
uniform float u_shadow_ink_near;
uniform float u_shadow_ink_far;
uniform float u_occluder_scale;        // visibility G -> fraction of the falloff distance

#if TONE_TARGET
layout(location = 0) out highp uint o_tone;
#else
layout(location = 0) out vec4 o_colour;
#endif

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
#if INK_CACHE
  highp uvec4 cached = texelFetch(u_ink_cache, pixel, 0);
  vec3 normal = normal_from_bits(cached.w);
#else
  highp uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  vec3 normal = gbuffer_normal(texel);
  float lod = float(texel.w & 0xFFu) * (1.0 / kLodSteps);
#endif
#if DIRECTIONAL_LIGHT
  vec3 to_light = u_to_light;
  float lambert = max(dot(normal, to_light), 0.0);
#else
  vec3 to_light = normalize(u_light_position_m - surface_position_m(pixel));
  float in_cone = clamp((dot(-to_light, u_spot_direction) - u_spot_cone.x) * u_spot_cone.y, 0.0, 1.0);
  float lambert = max(dot(normal, to_light), 0.0) * in_cone;
#endif
  float tone = u_ambient_tone + (1.0 - u_ambient_tone) * lambert;
#if PROJECTOR
  tone = min(tone + projected_light(surface_position_m(pixel), normal), 1.0);
#endif
#if ENVIRONMENT
  // Up to paper; exactly nothing where the probe gives nothing (intensity 0, a black probe).
  tone += min(environment_light(normal), max(1.0 - tone, 0.0));
#endif

#if INK_CACHE
  highp uint light_knots_4_5 = cached.z & 0xFFFFu;
  float base_ink = tam_ink_from_layers(cached.x, ink_cache_layer1(cached.x, light_knots_4_5), tone);
#else
  float base_ink = tam_ink(unpackUnorm2x16(texel.x) * kHatchCoordinatePeriodTiles, lod, tone);
#endif
  float base_target = u_darkest_ink * (1.0 - tone);

  vec2 visibility = texelFetch(u_visibility, pixel, 0).rg;
  float shadow = 1.0 - visibility.r;
  // Martinec: the shadow's hatch thins with distance from its occluder.
  float shadow_target = mix(u_shadow_ink_near, u_shadow_ink_far,
                            clamp(visibility.g * u_occluder_scale, 0.0, 1.0));
  float total_target = base_target + shadow * max(shadow_target - base_target, 0.0);
  float layer_target = clamp((total_target - base_target) / max(1.0 - base_target, 1e-3), 0.0, 1.0);
#if TONE_TARGET
  o_tone = floatBitsToUint(1.0 - total_target);
#else
  float cross_tone = 1.0 - layer_target * u_inverse_darkest_ink;
#if INK_CACHE
  float cross_ink = tam_ink_from_layers(cached.y, ink_cache_layer1(cached.y, cached.z >> 16),
                                        cross_tone);
#else
  float cross_ink = tam_ink(unpackUnorm2x16(texel.y) * kHatchCoordinatePeriodTiles, lod, cross_tone);
#endif
  float ink = 1.0 - (1.0 - base_ink) * (1.0 - cross_ink);
  o_colour = inked_colour(ink);
#if OUTLINE && INK_CACHE
  if (ink_cache_outline(cached)) o_colour = vec4(u_outline_ink_srgb, 1.0);
#elif OUTLINE
  if (texelFetch(u_outline_edges, pixel, 0).r > 0.5) o_colour = vec4(u_outline_ink_srgb, 1.0);
#endif
#endif
}
