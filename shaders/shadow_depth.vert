#version 300 es
// Shadow-map depth from the light.
layout(location = 0) in vec3 a_position;

uniform highp mat4 u_model;
uniform highp mat4 u_light_view_projection;

void main() { gl_Position = u_light_view_projection * (u_model * vec4(a_position, 1.0)); }
