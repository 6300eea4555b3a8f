#version 300 es
// Percentage-closer soft shadows (technique `pcss`, Fernando 2005). Output R: light
// visibility (1 lit ... 0 shadowed), G: distance receiver-blocker / occluder range, A: 1.
// Defined by the technique: BLOCKER_TAPS, FILTER_TAPS (rotated Poisson taps of each step),
// TAP_ARRAY_SIZE (the larger) and DIRECTIONAL_LIGHT. All depths compared are the map's; all
// depths reasoned about (receiver, blocker, penumbra) are linear light-space metres.
precision highp float;
precision highp int;
precision highp sampler2DShadow;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"
#include "light_depth_lookup.glsl"
#include "rotated_taps.glsl"

uniform highp sampler2DShadow u_shadow_compare;  // compare LEQUAL, LINEAR: 2x2 PCF per tap
uniform highp sampler2D u_shadow_depth;          // the same depth, raw, NEAREST
uniform vec2 u_taps[TAP_ARRAY_SIZE];             // Poisson disc, unit radius (max of the two)
// The light's radius in map uv per metre of penumbra geometry. Point: light radius over the
// map's width at unit depth, so a blocker at z_b shades a receiver at z_r over a radius
// u_light_radius_uv * (z_r - z_b) / (z_r * z_b); directional: also divided by the light's
// distance, radius u_light_radius_uv * (z_r - z_b).
uniform float u_light_radius_uv;
uniform float u_near_m;                          // the map's near plane: the nearest blocker
uniform vec2 u_filter_radius_range_uv;           // clamp of the filter radius (min, max)
uniform float u_max_search_radius_uv;
uniform float u_tangent_step_m;                  // for the receiver plane's depth gradient
uniform float u_max_depth_slope;                 // |d depth / d uv| limit (grazing receivers)
uniform float u_inverse_occluder_range_m;

layout(location = 0) out vec4 o_visibility;

// Map uv radius of the penumbra a blocker at depth blocker_m casts on a receiver at receiver_m.
float penumbra_radius_uv(float receiver_m, float blocker_m) {
#if DIRECTIONAL_LIGHT
  return u_light_radius_uv * (receiver_m - blocker_m);
#else
  return u_light_radius_uv * (receiver_m - blocker_m) / (receiver_m * blocker_m);
#endif
}

vec3 light_coord(vec3 position_m) {
  vec4 clip = u_light_texture_matrix * vec4(position_m, 1.0);
  return clip.xyz / clip.w;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  vec3 normal = gbuffer_normal(texelFetch(u_gbuffer, pixel, 0));
  vec3 biased = biased_position_m(surface_position_m(pixel), normal);
  vec4 clip = u_light_texture_matrix * vec4(biased, 1.0);
  vec3 coord = clip.xyz / clip.w;
#if DIRECTIONAL_LIGHT
  float receiver_m = light_depth_m(coord.z);
#else
  float receiver_m = clip.w;  // a perspective clip w is the depth along the light's axis
#endif

  // Receiver-plane depth bias (Isidoro 2006): a wide kernel reads the map far from the
  // pixel, where a tilted receiver is nearer or farther from the light. Projective maps send
  // planes to planes, so the map depth of the tangent plane is affine in map uv: its gradient
  // from two tangent points, solved without a branch (determinant floored, slope clamped).
  vec3 tangent = normalize(abs(normal.y) < 0.9 ? cross(normal, vec3(0.0, 1.0, 0.0))
                                               : cross(normal, vec3(1.0, 0.0, 0.0)));
  vec3 bitangent = cross(normal, tangent);
  vec3 du = light_coord(biased + tangent * u_tangent_step_m) - coord;
  vec3 dv = light_coord(biased + bitangent * u_tangent_step_m) - coord;
  float det = du.x * dv.y - du.y * dv.x;
  float safe_det = (det < 0.0 ? -1.0 : 1.0) * max(abs(det), 1e-12);
  vec2 depth_slope = vec2(du.z * dv.y - dv.z * du.y, dv.z * du.x - du.z * dv.x) / safe_det;
  depth_slope *= min(1.0, u_max_depth_slope / max(length(depth_slope), 1e-12));

  mat2 rotation = tap_rotation();

  // Step 1: blockers — the average linear depth of map texels nearer than the receiver in
  // the region through which the receiver sees the light (its cone cut at the near plane).
  float search_uv = min(penumbra_radius_uv(receiver_m, u_near_m), u_max_search_radius_uv);
  float blocker_sum_m = 0.0;
  float blocker_count = 0.0;
  for (int i = 0; i < BLOCKER_TAPS; ++i) {
    vec2 offset = rotation * u_taps[i] * search_uv;
    float depth = textureLod(u_shadow_depth, coord.xy + offset, 0.0).r;
    float blocked = depth < coord.z + dot(depth_slope, offset) ? 1.0 : 0.0;
    blocker_sum_m += blocked * light_depth_m(depth);
    blocker_count += blocked;
  }
  // No blocker: lit. Made arithmetic-safe rather than branched (llvmpipe runs both sides):
  // with no blocker the "average" is the receiver itself, a zero penumbra, no division by 0.
  float any_blocker = min(blocker_count, 1.0);
  float blocker_m = (blocker_sum_m + (1.0 - any_blocker) * receiver_m) / max(blocker_count, 1.0);

  // Step 2: the penumbra from similar triangles, then percentage-closer filtering over it.
  float filter_uv = clamp(penumbra_radius_uv(receiver_m, blocker_m), u_filter_radius_range_uv.x,
                          u_filter_radius_range_uv.y);
  float lit = 0.0;
  for (int i = 0; i < FILTER_TAPS; ++i) {
    vec2 offset = rotation * u_taps[i] * filter_uv;
    lit += textureLod(u_shadow_compare, vec3(coord.xy + offset, coord.z + dot(depth_slope, offset)), 0.0);
  }
  float visibility = mix(1.0, lit * (1.0 / float(FILTER_TAPS)), any_blocker);
  float occluder_m = max(receiver_m - blocker_m, 0.0);
  o_visibility = outside_light_map(clip, coord)
                     ? vec4(1.0, 0.0, 0.0, 1.0)
                     : vec4(visibility, clamp(occluder_m * u_inverse_occluder_range_m, 0.0, 1.0), 0.0, 1.0);
}
