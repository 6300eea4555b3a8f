#version 300 es
// The glowing objects' mask from the G-buffer's object ids (npr/glow_pass.h), drawn at the
// glow buffer's resolution: 1 where a glowing object is visible at this pixel's centre.
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"

uniform highp usampler2D u_gbuffer;
uniform highp uint u_glowing[8];  // bit (id % 32) of word id / 32: object id glows
uniform highp vec2 u_gbuffer_per_glow_px;

layout(location = 0) out vec4 o_mask;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy * u_gbuffer_per_glow_px);
  highp uint w = texelFetch(u_gbuffer, pixel, 0).w;
  highp uint id = gbuffer_object_id(w);
  bool glows = gbuffer_present(w) && ((u_glowing[id >> 5] >> (id & 31u)) & 1u) != 0u;
  o_mask = vec4(glows ? 1.0 : 0.0);
}
