#version 300 es
// Technique `area`: blocked-sample counts (R + G, one 8-bit unit per blocked sample) to
// visibility = 1 - blocked / samples. Output R: visibility, G: 0 (one average has no single
// occluder distance), A: 1. Drawn on receiver pixels only (stencil).
precision highp float;

uniform highp sampler2D u_blocked_counts;
uniform float u_units_per_sample;  // 255 / samples: a channel's value to a fraction of samples

layout(location = 0) out vec4 o_visibility;

void main() {
  vec2 counts = texelFetch(u_blocked_counts, ivec2(gl_FragCoord.xy), 0).rg;
  o_visibility = vec4(clamp(1.0 - (counts.r + counts.g) * u_units_per_sample, 0.0, 1.0), 0.0, 0.0, 1.0);
}
