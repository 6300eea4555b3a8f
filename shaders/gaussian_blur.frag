#version 300 es
// One direction of a separable Gaussian blur (npr/gaussian_kernel.h weights, centre first).
precision highp float;

uniform mediump sampler2D u_source;
uniform ivec2 u_step;  // (1, 0) across, (0, 1) up
uniform int u_radius;
uniform float u_weights[33];

layout(location = 0) out vec4 o_blurred;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  ivec2 last = textureSize(u_source, 0) - 1;
  vec4 sum = u_weights[0] * texelFetch(u_source, pixel, 0);
  for (int i = 1; i <= u_radius; ++i) {
    sum += u_weights[i] * (texelFetch(u_source, clamp(pixel + i * u_step, ivec2(0), last), 0) +
                           texelFetch(u_source, clamp(pixel - i * u_step, ivec2(0), last), 0));
  }
  o_blurred = sum;
}
