#version 300 es
// Camera G-buffer: view-independent world normal (for outlines and creases) and
// linear depth; the depth buffer itself is kept for the later passes' depth test.
precision highp float;

in highp vec3 v_world_position;
in mediump vec3 v_world_normal;
in highp vec2 v_hatch_uv;

uniform highp vec3 u_eye_m;
uniform highp float u_far_m;
uniform float u_object_id;

layout(location = 0) out vec4 o_normal_id;

void main() {
  vec3 normal = normalize(v_world_normal);
  if (!gl_FrontFacing) normal = -normal;
  o_normal_id = vec4(normal * 0.5 + 0.5, u_object_id);
}
