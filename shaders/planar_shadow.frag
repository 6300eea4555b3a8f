#version 300 es
// Planar shadows: shadow on the receiver's own pixels only (G-buffer object id), from
// caster points strictly between the plane and the light. The stencil (set by the
// technique) lets each pixel through once. Defined: DIRECTIONAL_LIGHT 0 or 1.
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"

in highp float v_height_m;
in highp vec4 v_projected;

uniform uint u_receiver_id;              // object index + 1, as the G-buffer stores it
uniform highp float u_light_height_m;    // P·L: the light's height above the plane (point)
                                         // or the cosine of its elevation (directional)
#if !DIRECTIONAL_LIGHT
uniform highp vec3 u_light_position_m;
#endif
uniform float u_inverse_occluder_range_m;

layout(location = 0) out vec4 o_visibility;

// Caster points closer to the plane than this cast nothing: the receiver itself (when it
// casts too) projects onto itself at height 0 ± rounding.
const highp float kMinCasterHeightM = 1e-4;

void main() {
  // Behind the plane, or at or above a point light (w <= 0): casts nothing here.
  if (v_height_m <= kMinCasterHeightM) discard;
#if !DIRECTIONAL_LIGHT
  if (v_height_m >= u_light_height_m) discard;
#endif
  highp uint flags = texelFetch(u_gbuffer, ivec2(gl_FragCoord.xy), 0).w;
  if (gbuffer_object_id(flags) != u_receiver_id) discard;
#if DIRECTIONAL_LIGHT
  // Along the light's direction, height / cos(elevation).
  float occluder_m = v_height_m / u_light_height_m;
#else
  // Similar triangles along the ray light -> caster -> plane.
  float occluder_m = v_height_m / u_light_height_m *
                     distance(u_light_position_m, v_projected.xyz / v_projected.w);
#endif
  o_visibility = vec4(0.0, clamp(occluder_m * u_inverse_occluder_range_m, 0.0, 1.0), 0.0, 1.0);
}
