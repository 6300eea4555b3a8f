#version 300 es
// Planar shadows (technique `planar`): a caster flattened onto one receiver's plane from
// the light. Heights above the plane and the projected point are linear in the caster's
// position, so the rasteriser's perspective-correct interpolation keeps them exact.
layout(location = 0) in vec3 a_position;

uniform highp mat4 u_model;
uniform highp mat4 u_view_projection;
uniform highp mat4 u_shadow_projection;  // onto the plane, from the light
uniform highp vec4 u_plane;              // n, d; n unit

out highp float v_height_m;              // the caster point's height above the plane
out highp vec4 v_projected;              // its image on the plane, homogeneous

void main() {
  highp vec4 world = u_model * vec4(a_position, 1.0);
  v_height_m = dot(u_plane, world);
  v_projected = u_shadow_projection * world;
  gl_Position = u_view_projection * v_projected;
}
