#version 300 es
// One point sample of an area light (technique `area`): the hard shadow-map test of this
// sample's map, written as a count — 1/255, one unit of an 8-bit channel, where the sample is
// blocked — that additive blending sums exactly over up to 255 samples per channel.
// Defined by the technique: DIRECTIONAL_LIGHT.
precision highp float;
precision highp int;
precision highp sampler2DShadow;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"
#include "light_depth_lookup.glsl"

uniform highp sampler2DShadow u_shadow_compare;  // compare LEQUAL, NEAREST: one hard test

layout(location = 0) out vec4 o_blocked_count;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 normal = gbuffer_normal(texelFetch(u_gbuffer, pixel, 0));
  vec4 clip = u_light_texture_matrix * vec4(biased_position_m(surface_position_m(pixel), normal), 1.0);
  vec3 coord = clip.xyz / clip.w;
  float blocked = outside_light_map(clip, coord) ? 0.0 : 1.0 - textureLod(u_shadow_compare, coord, 0.0);
  o_blocked_count = vec4(blocked * (1.0 / 255.0));
}
