// Reading the camera G-buffer in a full-screen pass (layout in gbuffer_layout.glsl).
uniform highp sampler2D u_camera_depth;
uniform highp usampler2D u_gbuffer;
uniform highp mat4 u_inverse_view_projection;
uniform highp vec2 u_viewport_px;

struct Surface {
  bool present;
  highp vec3 position_m;
  highp vec3 normal;
  highp vec2 light_uv;
  highp vec2 shadow_uv;
  highp float lod;
  int object_id;
  bool receives_shadow;
};

Surface read_surface(ivec2 pixel) {
  Surface s;
  highp uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  s.present = (texel.w & 0x20000u) != 0u;
  highp float depth = texelFetch(u_camera_depth, pixel, 0).r;
  highp vec4 ndc = vec4((vec2(pixel) + 0.5) / u_viewport_px * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  highp vec4 world = u_inverse_view_projection * ndc;
  s.position_m = world.xyz / world.w;
  s.light_uv = unpackUnorm2x16(texel.x);
  s.shadow_uv = unpackUnorm2x16(texel.y);
  s.normal = octahedral_decode(unpackSnorm2x16(texel.z));
  s.lod = float(texel.w & 0xFFu) / kLodSteps;
  s.object_id = int((texel.w >> 8) & 0xFFu);
  s.receives_shadow = (texel.w & 0x10000u) != 0u;
  return s;
}
