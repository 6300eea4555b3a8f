#version 300 es
// A mirror plane's reflection into the main output (frame/mirror_composite_pass.h): on the
// pixels whose visible surface is this mirror's face (object id, normal along the plane's), the
// ink of the scene mirrored in it, lightened by 1 − reflect, laid over the mirror's own ink.
// Ink over ink multiplies transmittances in linear light: the reflection's transmittance is
// 1 − reflect·(1 − ink/paper), so its paper adds nothing and reflect = 0 leaves the mirror as
// it is. The multiply is the blend (destination × source) of sRGB-encoded values, which is the
// linear product for a pure power curve and within 1/255 of it for sRGB's.
// VISIBILITY_OUTPUT 1: the visibility of the surface seen in the mirror instead, as float bits
// into an R32UI target (`render --aux reflection`); pixels it does not write keep -1.
precision highp float;
precision highp int;

#include "gbuffer_layout.glsl"

uniform highp usampler2D u_gbuffer;            // the camera's
uniform highp usampler2D u_reflected_gbuffer;  // the reflection's
uniform mediump sampler2D u_reflected;         // its ink, or its visibility
uniform highp uint u_mirror_id;                // object index + 1
uniform highp vec3 u_mirror_normal;
uniform highp float u_min_normal_cos;
uniform highp float u_reflect;
uniform highp vec3 u_paper_linear;

#if VISIBILITY_OUTPUT
layout(location = 0) out highp uvec4 o_visibility_bits;
#else
layout(location = 0) out mediump vec4 o_transmittance;
#endif

highp vec3 srgb_decode(highp vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}
highp vec3 srgb_encode(highp vec3 c) {
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  if (!gbuffer_present(texel.w) || gbuffer_object_id(texel.w) != u_mirror_id) discard;
  vec3 normal = octahedral_decode(unpackSnorm2x16(texel.z));
  if (dot(normal, u_mirror_normal) < u_min_normal_cos) discard;  // another face of the object
  if (!gbuffer_present(texelFetch(u_reflected_gbuffer, pixel, 0).w)) discard;  // shows nothing
  vec4 reflected = texelFetch(u_reflected, pixel, 0);
#if VISIBILITY_OUTPUT
  o_visibility_bits = uvec4(floatBitsToUint(reflected.r), 0u, 0u, 0u);
#else
  vec3 transmittance = clamp(srgb_decode(reflected.rgb) / u_paper_linear, 0.0, 1.0);
  o_transmittance = vec4(srgb_encode(1.0 - u_reflect * (1.0 - transmittance)), 1.0);
#endif
}
