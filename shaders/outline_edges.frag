#version 300 es
// Outline edges from the camera G-buffer (npr/outline_pass.h), one R8 mask texel per pixel:
// 1 on the near side of a silhouette or on one side of a crease, u_radius_px wide.
// * Depth: the second difference of inverse view depth across each of four neighbour pairs
//   at the radius, relative to the centre's. 1/z is affine in screen space on any plane, so a
//   floor seen at a grazing angle gives exactly none, however fast its depth grows; a step
//   gives one whatever its distance. Only the nearer side is marked (the line hugs the
//   object, one radius wide).
// * Normals: a neighbour on the +x/+y half of the ring whose normal turns more than the
//   crease angle marks the centre, so a crease is marked on one side, one radius wide.
// * A surface next to background is a silhouette.
// Runs only when the G-buffer or the width changed.
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"
#include "gbuffer_read.glsl"

uniform highp vec2 u_depth_to_inverse_z;  // 1/z_view = x + y * window depth (perspective)
uniform float u_depth_edge_ratio;          // relative 1/z second difference that is an edge
uniform float u_crease_cos;                // cos of the crease angle
uniform int u_radius_px;                   // the line's width in pixels, >= 1

layout(location = 0) out vec4 o_edge;

const int kDirections = 4;  // +x, +y, +x+y, +x-y; each with its opposite

struct Tap {
  bool present;
  float inverse_z;
  vec3 normal;
};

bool on_screen(ivec2 pixel) {
  return all(greaterThanEqual(pixel, ivec2(0))) && all(lessThan(pixel, textureSize(u_gbuffer, 0)));
}

Tap tap(ivec2 pixel) {
  Tap t;
  highp uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  t.present = gbuffer_present(texel.w);
  t.inverse_z = u_depth_to_inverse_z.x + u_depth_to_inverse_z.y * texelFetch(u_camera_depth, pixel, 0).r;
  t.normal = gbuffer_normal(texel);
  return t;
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  Tap centre = tap(pixel);
  if (!centre.present) {
    o_edge = vec4(0.0);
    return;
  }
  int diagonal = int(round(float(u_radius_px) * 0.7071));
  ivec2 offsets[kDirections] = ivec2[](ivec2(u_radius_px, 0), ivec2(0, u_radius_px),
                                       ivec2(diagonal, diagonal), ivec2(diagonal, -diagonal));
  bool edge = false;
  for (int i = 0; i < kDirections; ++i) {
    // A tap off screen is the other one mirrored through the centre (no kink, no crease): a
    // surface cut by the frame is not outlined along it.
    bool ahead_on = on_screen(pixel + offsets[i]), behind_on = on_screen(pixel - offsets[i]);
    Tap ahead = ahead_on ? tap(pixel + offsets[i]) : centre;
    Tap behind = behind_on ? tap(pixel - offsets[i]) : centre;
    if (!ahead_on && behind_on) ahead.inverse_z = 2.0 * centre.inverse_z - behind.inverse_z;
    if (!behind_on && ahead_on) behind.inverse_z = 2.0 * centre.inverse_z - ahead.inverse_z;
    edge = edge || !ahead.present || !behind.present;
    float curvature = ahead.inverse_z + behind.inverse_z - 2.0 * centre.inverse_z;
    // Nearer than the pair's mean (larger 1/z) and off the pair's line: the near side of a step.
    edge = edge || (-curvature > u_depth_edge_ratio * centre.inverse_z);
    edge = edge || dot(centre.normal, ahead.normal) < u_crease_cos;
  }
  o_edge = vec4(edge ? 1.0 : 0.0);
}
