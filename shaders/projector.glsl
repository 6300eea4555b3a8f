// The slide projector (scene/projector.h): the tone its image adds at a surface point.
// Projective texture coordinates are used only in front of it (clip w > 0; dividing by a
// negative w would mirror the slide onto what lies behind) and inside its frustum, on
// surfaces that face it. Compiled in only for scenes with a projector (PROJECTOR 1).
uniform highp mat4 u_projector_view_projection;
uniform highp vec3 u_projector_position_m;
uniform mediump sampler2D u_gobo;
uniform float u_projector_intensity;

float projected_light(highp vec3 position_m, vec3 normal) {
  highp vec4 clip = u_projector_view_projection * vec4(position_m, 1.0);
  highp vec2 ndc = clip.xy / max(clip.w, 1e-6);
  bool inside = clip.w > 1e-6 && all(lessThanEqual(abs(ndc), vec2(1.0)));
  float facing = max(dot(normal, normalize(u_projector_position_m - position_m)), 0.0);
  float slide = textureLod(u_gobo, clamp(ndc * 0.5 + 0.5, 0.0, 1.0), 0.0).r;
  return inside ? u_projector_intensity * slide * facing : 0.0;
}
