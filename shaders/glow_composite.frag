#version 300 es
// Lays the blurred glow mask over the picture as a tint towards the glow colour (alpha
// blending): added light would vanish on white paper, a tint shows on paper and ink alike.
precision mediump float;

uniform mediump sampler2D u_glow;
uniform vec3 u_glow_srgb;
uniform float u_strength;
uniform highp vec2 u_inverse_output_px;

layout(location = 0) out vec4 o_colour;

void main() {
  float glow = texture(u_glow, gl_FragCoord.xy * u_inverse_output_px).r;
  o_colour = vec4(u_glow_srgb, clamp(u_strength * glow, 0.0, 1.0));
}
