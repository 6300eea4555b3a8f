#version 300 es
// Pen-and-ink shading, full screen over the G-buffer: tone from N.L drawn with the tonal
// art map along the surface; where the visibility says shadow, a second hatch crosses it.
// Ink layers combine as coverage, 1 - (1 - a)(1 - b), and the crossing layer is solved for
// the shadow's target tone, so the sum is the tone asked for (never a product of colours).
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"

uniform highp sampler2D u_visibility;
uniform mediump sampler2DArray u_tam;  // layer 0: tones 0,1,2,3; layer 1: tones 3,4,5, paper
uniform highp vec3 u_light_position_m;
uniform vec3 u_light_direction;
uniform bool u_directional;
uniform float u_ambient_tone;
uniform float u_darkest_ink;
uniform float u_shadow_ink_near;
uniform float u_shadow_ink_far;
uniform float u_occluder_range_m;
uniform float u_occluder_falloff_m;
uniform mediump sampler2D u_ink_ramp;

layout(location = 0) out vec4 o_colour;

// The tonal art map's blend at tone t (tonal_art_map.h: hat weights on the knots 0..6,
// knot 6 = paper). The two knots around t are in one layer; no branch (llvmpipe would run
// both sides), one fetch.
float tam_ink(vec2 uv, float lod, float t) {
  float s = clamp(t, 0.0, 1.0) * 6.0;
  float layer = s >= 3.0 ? 1.0 : 0.0;
  vec4 weights = max(1.0 - abs(s - 3.0 * layer - vec4(0.0, 1.0, 2.0, 3.0)), 0.0);
  return dot(textureLod(u_tam, vec3(uv, layer), lod), weights);
}

// Ink coverage -> sRGB-encoded colour, from a 256-entry ramp made on the CPU.
vec4 inked_colour(float ink) {
  return textureLod(u_ink_ramp, vec2(ink * (255.0 / 256.0) + 0.5 / 256.0, 0.5), 0.0);
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  Surface surface = read_surface(pixel);
  if (!surface.present) {
    o_colour = inked_colour(0.0);
    return;
  }
  vec3 to_light = u_directional ? -u_light_direction
                                : normalize(u_light_position_m - surface.position_m);
  float lambert = max(dot(surface.normal, to_light), 0.0);
  float tone = u_ambient_tone + (1.0 - u_ambient_tone) * lambert;

  float base_ink = tam_ink(surface.light_uv, surface.lod, tone);
  float base_target = u_darkest_ink * (1.0 - tone);

  vec4 visibility = texelFetch(u_visibility, pixel, 0);
  float shadow = 1.0 - visibility.r;
  // Martinec: the shadow's hatch thins with distance from its occluder.
  float occluder_m = visibility.g * u_occluder_range_m;
  float shadow_target = mix(u_shadow_ink_near, u_shadow_ink_far,
                            clamp(occluder_m / u_occluder_falloff_m, 0.0, 1.0));
  float total_target = base_target + shadow * max(shadow_target - base_target, 0.0);
  float layer_target = clamp((total_target - base_target) / max(1.0 - base_target, 1e-3), 0.0, 1.0);
  float cross_ink = tam_ink(surface.shadow_uv, surface.lod, 1.0 - layer_target / u_darkest_ink);
  float ink = 1.0 - (1.0 - base_ink) * (1.0 - cross_ink);
  o_colour = inked_colour(ink);
}
