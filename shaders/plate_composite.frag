#version 300 es
// Mixed reality: the camera plate wherever no virtual object is seen (frame/plate_composite_pass.h).
// On a real surface a virtual shadow scales the plate by the surface's ρ (per channel, as
// the photo's own shadows do), weighted by how much it is not already in a real shadow; virtual
// objects' pixels are left to the hatching pass's ink.
precision highp float;
precision highp int;
precision highp usampler2D;

#include "gbuffer_layout.glsl"

uniform highp usampler2D u_gbuffer;
uniform highp sampler2D u_visibility;
uniform mediump sampler2D u_plate;
uniform mediump sampler2D u_real_shadow;
uniform mediump sampler2D u_objects;  // per object id: rgb ρ, a = 1 real
uniform highp vec2 u_viewport_px;

layout(location = 0) out vec4 o_colour;

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  highp uint w = texelFetch(u_gbuffer, pixel, 0).w;
  bool present = gbuffer_present(w);
  vec4 object = texelFetch(u_objects, ivec2(int(gbuffer_object_id(w)), 0), 0);
  if (present && object.a < 0.5) discard;  // a virtual object: its ink stays
  // The plate's rows run top to bottom, GL's window rows bottom to top.
  vec2 uv = vec2(gl_FragCoord.x, u_viewport_px.y - gl_FragCoord.y) / u_viewport_px;
  vec3 plate = texture(u_plate, uv).rgb;
  float shadow = present ? 1.0 - texelFetch(u_visibility, pixel, 0).r : 0.0;
  float virtual_only = shadow * (1.0 - texture(u_real_shadow, uv).r);
  o_colour = vec4(plate * mix(vec3(1.0), object.rgb, virtual_only), 1.0);
}
