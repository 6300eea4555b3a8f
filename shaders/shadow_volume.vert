#version 300 es
// Shadow volumes (technique `volume`): the camera depth pre-pass and the volumes
// themselves, both through the technique's infinite-far projection. One shader and
// `invariant` make a near cap rasterise to exactly the depth the pre-pass stored for the
// caster's own triangle. w = 0 vertices are points at infinity, away from the light.
layout(location = 0) in vec4 a_position;  // scene meshes supply xyz; w defaults to 1

uniform highp mat4 u_model;
uniform highp mat4 u_view_projection;

invariant gl_Position;

#ifdef CLIP_PLANE
// The depth pre-pass of a mirror's reflection: the signed distance to the clip plane
// (view/frame_view.h), so nothing behind the mirror stores depth.
uniform highp vec4 u_clip_plane;
out highp float v_clip_distance;
#endif

void main() {
  gl_Position = u_view_projection * (u_model * a_position);
#ifdef CLIP_PLANE
  v_clip_distance = dot(u_clip_plane, u_model * a_position);
#endif
}
