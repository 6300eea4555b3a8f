// Looking a surface point up in a light's depth map (shadows/light_depth_map.h sets these
// uniforms). Needs DIRECTIONAL_LIGHT (0 point: perspective map; 1 directional: orthographic).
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

highp float light_depth_m(highp float d) {
#if DIRECTIONAL_LIGHT
  return u_depth_to_m.x + u_depth_to_m.z * d;
#else
  return u_depth_to_m.x / (u_depth_to_m.y - u_depth_to_m.z * d);
#endif
}

// The point moved off its surface in world units: a constant step towards the light plus a
// normal offset of a few texels (texel size at this distance), grown with the slope (grazing
// surfaces need the most).
highp vec3 biased_position_m(highp vec3 position_m, vec3 normal) {
#if DIRECTIONAL_LIGHT
  vec3 to_light = u_to_light;
  float normal_offset_m = u_normal_offset_m;
#else
  highp vec3 offset = u_light_position_m - position_m;
  float inverse_distance = inversesqrt(dot(offset, offset));
  vec3 to_light = offset * inverse_distance;
  float normal_offset_m = u_normal_offset_per_m / inverse_distance;
#endif
  float cos_angle = clamp(dot(normal, to_light), 0.0, 1.0);
  float sin_angle = sqrt(1.0 - cos_angle * cos_angle);
  return position_m + to_light * u_constant_bias_m + normal * (normal_offset_m * sin_angle);
}

// Outside the fitted frustum nothing casts: lit (GLES 3.0 has no border clamp).
bool outside_light_map(highp vec4 clip, highp vec3 coord) {
  return clip.w <= 0.0 || any(lessThan(coord, vec3(0.0))) || any(greaterThan(coord, vec3(1.0)));
}
