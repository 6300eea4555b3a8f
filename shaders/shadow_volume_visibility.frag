#version 300 es
// Shadow volumes' visibility: drawn where the stencil count is non-zero (inside some
// volume); the stencil there is the technique's own, so whether the pixel receives
// shadows comes from the G-buffer. Occluder distance is unknown to volumes: 0.
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"

layout(location = 0) out vec4 o_visibility;

void main() {
  highp uint flags = texelFetch(u_gbuffer, ivec2(gl_FragCoord.xy), 0).w;
  if ((flags & 0x10000u) == 0u) discard;  // receives-shadow bit (gbuffer_layout.glsl)
  o_visibility = vec4(0.0, 0.0, 0.0, 1.0);
}
