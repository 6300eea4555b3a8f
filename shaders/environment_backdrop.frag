#version 300 es
// The environment probe as the backdrop (scene [environment] irradiance_only = false).
// CACHED_COPY 0: every pixel of a texture of its own gets the probe's tone in the view
// direction (above the style's ambient tone, as a surface's), hatched in screen space with the
// tonal art map's light layer: one fetch of a small equirectangular tone map made at load
// (scene/environment.h), one of the map, one of the ink ramp. It depends on the camera, size and
// style only, so it is drawn again only when they change (npr/environment_backdrop.h).
// CACHED_COPY 1: that texture laid where no surface is (stencil), one fetch a pixel.
precision highp float;

layout(location = 0) out vec4 o_colour;

#if CACHED_COPY
uniform mediump sampler2D u_inked_backdrop;

void main() { o_colour = texelFetch(u_inked_backdrop, ivec2(gl_FragCoord.xy), 0); }
#else
#include "tam_ink.glsl"

// Window coordinates (x, y, depth, 1) to world (frame::window_to_world).
uniform highp mat4 u_window_to_world;
uniform mediump sampler2D u_backdrop_tone;  // equirect: u azimuth from +z to +x, v from +y
uniform float u_inverse_tam_texels;         // one map texel a pixel at level 0
uniform float u_ambient_tone;               // the style's, as the surfaces' floor

const float kPi = 3.14159265;

void main() {
  highp vec4 near = u_window_to_world * vec4(gl_FragCoord.xy, 0.0, 1.0);
  highp vec4 far = u_window_to_world * vec4(gl_FragCoord.xy, 1.0, 1.0);
  highp vec3 view = normalize(far.xyz / far.w - near.xyz / near.w);
  vec2 uv = vec2(fract(atan(view.x, view.z) / (2.0 * kPi)), acos(clamp(view.y, -1.0, 1.0)) / kPi);
  // Shaded as a surface the probe lights fully: never darker than the style's ambient.
  float tone = u_ambient_tone + (1.0 - u_ambient_tone) * textureLod(u_backdrop_tone, uv, 0.0).r;
  o_colour = inked_colour(tam_ink(gl_FragCoord.xy * u_inverse_tam_texels, 0.0, tone));
}
#endif
