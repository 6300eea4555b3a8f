#version 300 es
// Shadow-map visibility (techniques `map` and `pcf`). Output R: light visibility
// (1 lit ... 0 shadowed), G: distance receiver-occluder / occluder range, A: 1.
// Defined by the technique: TAP_COUNT (1 = one compare, else rotated Poisson taps) and
// DIRECTIONAL_LIGHT (0 point: perspective map; 1 directional: orthographic map).
// Drawn only on receiver pixels (stencil) inside the light frustum's screen bounds
// (scissor); everything else stays cleared to lit. Per-frame constants come folded from
// the CPU: llvmpipe pays for every per-pixel operation, on both sides of every branch.
precision highp float;
precision highp int;
precision highp sampler2DShadow;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"

uniform highp sampler2DShadow u_shadow_compare;  // compare LEQUAL; LINEAR = 2x2 PCF per tap
uniform highp sampler2D u_shadow_depth;          // the same depth, raw, NEAREST
// World to light texture space: the light's view-projection followed by the NDC -> [0, 1]
// scale and bias, so coord = clip.xyz / clip.w directly.
uniform highp mat4 u_light_texture_matrix;
#if DIRECTIONAL_LIGHT
uniform vec3 u_to_light;                         // unit, towards the light
uniform float u_normal_offset_m;                 // normal offset at full slope
#else
uniform highp vec3 u_light_position_m;
uniform float u_normal_offset_per_m;             // normal offset at full slope, per m from the light
#endif
uniform float u_constant_bias_m;
// Light depth (0..1) back to metres. Point: near*far / (far - (far - near) * d);
// directional: near + (far - near) * d. x = near*far or near, y = far, z = far - near.
uniform vec3 u_depth_to_m;
#if TAP_COUNT > 1
uniform vec2 u_taps[TAP_COUNT];                  // Poisson disc, unit radius
uniform float u_filter_radius_uv;                // filter radius in map coordinates
#endif
uniform float u_inverse_occluder_range_m;

layout(location = 0) out vec4 o_visibility;

float light_depth_m(float d) {
#if DIRECTIONAL_LIGHT
  return u_depth_to_m.x + u_depth_to_m.z * d;
#else
  return u_depth_to_m.x / (u_depth_to_m.y - u_depth_to_m.z * d);
#endif
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  highp uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  vec3 normal = gbuffer_normal(texel);
  vec3 position_m = surface_position_m(pixel);
#if DIRECTIONAL_LIGHT
  vec3 to_light = u_to_light;
  float normal_offset_m = u_normal_offset_m;
#else
  vec3 offset = u_light_position_m - position_m;
  float inverse_distance = inversesqrt(dot(offset, offset));
  vec3 to_light = offset * inverse_distance;
  float normal_offset_m = u_normal_offset_per_m / inverse_distance;
#endif
  // Bias in world units: a constant step towards the light plus a normal offset of a few
  // texels (texel size at this distance), grown with the slope (grazing surfaces need the most).
  float cos_angle = clamp(dot(normal, to_light), 0.0, 1.0);
  float sin_angle = sqrt(1.0 - cos_angle * cos_angle);
  vec3 biased = position_m + to_light * u_constant_bias_m + normal * (normal_offset_m * sin_angle);
  vec4 clip = u_light_texture_matrix * vec4(biased, 1.0);
  vec3 coord = clip.xyz / clip.w;
  // Outside the fitted frustum nothing casts: lit (GLES 3.0 has no border clamp).
  bool outside = clip.w <= 0.0 || any(lessThan(coord, vec3(0.0))) ||
                 any(greaterThan(coord, vec3(1.0)));
#if TAP_COUNT == 1
  float visibility = textureLod(u_shadow_compare, coord, 0.0);
#else
  // A per-pixel rotation of the Poisson taps from interleaved gradient noise (Jimenez
  // 2014), turning banding into fine noise the hatching hides. The rotation is built from
  // t = tan(angle / 2) in [-1, 1] rationally — no sin/cos per pixel.
  float t = 2.0 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715)))) - 1.0;
  float scale = u_filter_radius_uv / (1.0 + t * t);
  vec2 cs = vec2(1.0 - t * t, 2.0 * t) * scale;  // (cos, sin) * radius
  mat2 rotation = mat2(cs.x, cs.y, -cs.y, cs.x);
  float visibility = 0.0;
  for (int i = 0; i < TAP_COUNT; ++i) {
    visibility += textureLod(u_shadow_compare, vec3(coord.xy + rotation * u_taps[i], coord.z), 0.0);
  }
  visibility *= 1.0 / float(TAP_COUNT);
#endif
  float blocker_depth = textureLod(u_shadow_depth, coord.xy, 0.0).r;
#if DIRECTIONAL_LIGHT
  float receiver_m = light_depth_m(coord.z);
#else
  float receiver_m = clip.w;  // a perspective clip w is the depth along the light's axis
#endif
  float occluder_m = blocker_depth < coord.z ? max(receiver_m - light_depth_m(blocker_depth), 0.0) : 0.0;
  o_visibility = outside ? vec4(1.0, 0.0, 0.0, 1.0)
                         : vec4(visibility, clamp(occluder_m * u_inverse_occluder_range_m, 0.0, 1.0), 0.0, 1.0);
}
