#version 300 es
// The last pass's turn of the picture onto the screen (platform/display_transform_pass.h): each
// output pixel fetches exactly one picture texel, so a rotation or mirror is pixel-exact.
precision highp float;
precision highp int;

uniform mediump sampler2D u_picture;
uniform mat2 u_output_to_picture;  // about the centres, in doubled pixels (whole numbers)
uniform vec2 u_output_px;
uniform vec2 u_picture_px;

layout(location = 0) out vec4 o_colour;

void main() {
  // gl_FragCoord is at pixel centres: 2·(x + 0.5) − width is the doubled offset from the centre.
  vec2 picture = u_output_to_picture * (2.0 * gl_FragCoord.xy - u_output_px);
  o_colour = texelFetch(u_picture, ivec2(floor((picture + u_picture_px) * 0.5)), 0);
}
