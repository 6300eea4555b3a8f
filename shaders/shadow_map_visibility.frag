#version 300 es
// Shadow-map visibility (techniques `map` and `pcf`). Output R: light visibility
// (1 lit ... 0 shadowed), G: distance receiver-occluder / u_occluder_range_m, A: 1.
// TAP_COUNT (defined by the technique): 1 = one compare, else rotated Poisson taps.
precision highp float;
precision highp int;
precision highp sampler2DShadow;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"

uniform highp sampler2DShadow u_shadow_compare;  // compare LEQUAL; LINEAR = 2x2 PCF per tap
uniform highp sampler2D u_shadow_depth;          // the same depth, raw, NEAREST
uniform highp mat4 u_light_view_projection;
uniform highp vec3 u_light_position_m;
uniform vec3 u_light_direction;                  // towards the scene, unit
uniform bool u_directional;
uniform float u_constant_bias_m;
uniform float u_normal_offset_texels;
uniform float u_texel_m_at_unit_distance;        // perspective: texel size at 1 m; ortho: texel size
uniform float u_light_near_m;
uniform float u_light_far_m;
uniform vec2 u_taps[TAP_COUNT];                  // Poisson disc, unit radius
uniform float u_filter_radius_texels;
uniform float u_map_size_texels;
uniform float u_occluder_range_m;

layout(location = 0) out vec4 o_visibility;

float linear_light_depth_m(float window_depth) {
  if (u_directional) return mix(u_light_near_m, u_light_far_m, window_depth);
  float ndc = window_depth * 2.0 - 1.0;
  return 2.0 * u_light_near_m * u_light_far_m /
         (u_light_far_m + u_light_near_m - ndc * (u_light_far_m - u_light_near_m));
}

// Interleaved gradient noise (Jimenez 2014): a per-pixel rotation of the Poisson taps
// that turns banding into fine noise the hatching hides.
float rotation_angle() {
  return 6.2831853 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
}

void main() {
  Surface surface = read_surface(ivec2(gl_FragCoord.xy));
  if (!surface.present) {
    o_visibility = vec4(1.0, 0.0, 0.0, 0.0);
    return;
  }
  if (!surface.receives_shadow) {
    o_visibility = vec4(1.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 normal = surface.normal;
  vec3 position_m = surface.position_m;
  vec3 to_light = u_directional ? -u_light_direction : normalize(u_light_position_m - position_m);
  float cos_angle = clamp(dot(normal, to_light), 0.0, 1.0);
  float sin_angle = sqrt(1.0 - cos_angle * cos_angle);
  float distance_m = u_directional ? 1.0 : length(u_light_position_m - position_m);
  float texel_m = u_texel_m_at_unit_distance * distance_m;
  // Bias in world units: a constant step towards the light plus a normal offset of a few
  // texels, grown with the slope (grazing surfaces need the most).
  vec3 biased = position_m + to_light * u_constant_bias_m +
                normal * (u_normal_offset_texels * texel_m * sin_angle);
  vec4 clip = u_light_view_projection * vec4(biased, 1.0);
  if (clip.w <= 0.0) {
    o_visibility = vec4(1.0, 0.0, 0.0, 1.0);
    return;
  }
  vec3 coord = clip.xyz / clip.w * 0.5 + 0.5;
  // Outside the fitted frustum nothing casts: lit (GLES 3.0 has no border clamp).
  if (any(lessThan(coord, vec3(0.0))) || any(greaterThan(coord, vec3(1.0)))) {
    o_visibility = vec4(1.0, 0.0, 0.0, 1.0);
    return;
  }
#if TAP_COUNT == 1
  float visibility = textureLod(u_shadow_compare, coord, 0.0);
#else
  float angle = rotation_angle();
  mat2 rotation = mat2(cos(angle), sin(angle), -sin(angle), cos(angle)) *
                  (u_filter_radius_texels / u_map_size_texels);
  float visibility = 0.0;
  for (int i = 0; i < TAP_COUNT; ++i) {
    visibility += textureLod(u_shadow_compare, vec3(coord.xy + rotation * u_taps[i], coord.z), 0.0);
  }
  visibility *= 1.0 / float(TAP_COUNT);
#endif
  float blocker_depth = textureLod(u_shadow_depth, coord.xy, 0.0).r;
  float occluder_m = blocker_depth < coord.z
      ? max(linear_light_depth_m(coord.z) - linear_light_depth_m(blocker_depth), 0.0) : 0.0;
  o_visibility = vec4(visibility, clamp(occluder_m / u_occluder_range_m, 0.0, 1.0), 0.0, 1.0);
}
