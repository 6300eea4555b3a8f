#version 300 es
// Lays the outline mask (outline_edges.frag) over the inked picture in the style's ink:
// blended with the mask as alpha, which is 0 or 1, so mixing sRGB-encoded values is exact.
precision mediump float;

uniform mediump sampler2D u_edges;
uniform vec3 u_ink_srgb;

layout(location = 0) out vec4 o_colour;

void main() {
  o_colour = vec4(u_ink_srgb, texelFetch(u_edges, ivec2(gl_FragCoord.xy), 0).r);
}
