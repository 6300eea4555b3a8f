#version 300 es
// Shadow-map depth from the light.
layout(location = 0) in vec3 a_position;
layout(location = 2) in vec2 a_hatch_uv;

uniform highp mat4 u_model;
uniform highp mat4 u_light_view_projection;

out highp vec2 v_hatch_uv;  // billboards' alpha test (sprite_alpha.glsl)

void main() {
  v_hatch_uv = a_hatch_uv;
  gl_Position = u_light_view_projection * (u_model * vec4(a_position, 1.0));
}
