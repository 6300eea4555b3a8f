#version 300 es
// Shadow-map visibility through a depth cube map (techniques `map` and `pcf` for a point
// light among its casters, shadows/light_cube_depth_map.h). Output as
// shadow_map_visibility.frag: R visibility, G receiver-occluder distance / range, A 1.
// Defined by the technique: TAP_COUNT (1 = one compare, else rotated Poisson taps on the
// plane facing the light) and DIRECTIONAL_LIGHT 0.
precision highp float;
precision highp int;
precision highp samplerCubeShadow;
precision highp samplerCube;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"
#include "light_depth_lookup.glsl"
#include "rotated_taps.glsl"

uniform highp samplerCubeShadow u_shadow_cube_compare;  // compare LEQUAL
uniform highp samplerCube u_shadow_cube_depth;          // the same depth, raw, NEAREST
#if TAP_COUNT > 1
uniform vec2 u_taps[TAP_COUNT];                         // Poisson disc, unit radius
uniform float u_filter_radius_uv;                       // filter radius in face coordinates
#endif
uniform float u_inverse_occluder_range_m;

layout(location = 0) out vec4 o_visibility;

// The window depth of a point `axis_m` along its face's axis: light_depth_m inverted.
highp float face_depth(highp float axis_m) {
  return (u_depth_to_m.y - u_depth_to_m.x / axis_m) / u_depth_to_m.z;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  highp uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  highp vec3 from_light =
      biased_position_m(surface_position_m(pixel), gbuffer_normal(texel)) - u_light_position_m;
  highp vec3 extent = abs(from_light);
  highp float axis_m = max(extent.x, max(extent.y, extent.z));
  highp float reference = face_depth(axis_m);
#if TAP_COUNT == 1
  float visibility = texture(u_shadow_cube_compare, vec4(from_light, reference));
#else
  // One unit of face coordinates spans 2 * axis_m at the point's depth.
  highp vec3 helper = extent.y < 0.9 * axis_m ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
  highp vec3 tangent = normalize(cross(helper, from_light));
  highp vec3 bitangent = normalize(cross(from_light, tangent));
  mat2 rotation = tap_rotation() * (u_filter_radius_uv * 2.0 * axis_m);
  float visibility = 0.0;
  for (int i = 0; i < TAP_COUNT; ++i) {
    vec2 offset_m = rotation * u_taps[i];
    visibility += texture(u_shadow_cube_compare,
                          vec4(from_light + tangent * offset_m.x + bitangent * offset_m.y, reference));
  }
  visibility *= 1.0 / float(TAP_COUNT);
#endif
  float blocker_depth = texture(u_shadow_cube_depth, from_light).r;
  float occluder_m = blocker_depth < reference ? max(axis_m - light_depth_m(blocker_depth), 0.0) : 0.0;
  o_visibility = vec4(visibility, clamp(occluder_m * u_inverse_occluder_range_m, 0.0, 1.0), 0.0, 1.0);
}
