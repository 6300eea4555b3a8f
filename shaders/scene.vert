#version 300 es
// Shared by every camera pass (G-buffer, visibility, hatching): the same code and
// `invariant` make their depths bit-identical, so later passes depth-test LEQUAL
// against the G-buffer's depth and shade only the visible surface.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_hatch_uv;

uniform highp mat4 u_model;
uniform highp mat4 u_view_projection;
uniform mediump mat3 u_normal_matrix;

out highp vec3 v_world_position;
out mediump vec3 v_world_normal;
out highp vec2 v_hatch_uv;

invariant gl_Position;

void main() {
  highp vec4 world = u_model * vec4(a_position, 1.0);
  v_world_position = world.xyz;
  v_world_normal = u_normal_matrix * a_normal;
  v_hatch_uv = a_hatch_uv;
  gl_Position = u_view_projection * world;
}
