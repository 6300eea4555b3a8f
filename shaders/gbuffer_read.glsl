// Reading the camera G-buffer in a full-screen pass (layout in gbuffer_layout.glsl).
uniform highp sampler2D u_camera_depth;
uniform highp usampler2D u_gbuffer;
uniform highp mat4 u_inverse_view_projection;
uniform highp vec2 u_viewport_px;
// Window coordinates (pixel centre x, y, depth 0..1, 1) to world: the inverse
// view-projection with the viewport transform folded in on the CPU
// (frame::window_to_world in frame_view.h).
uniform highp mat4 u_window_to_world;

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

// World position of the visible surface at gl_FragCoord (one fetch, one matrix).
highp vec3 surface_position_m(ivec2 pixel) {
  highp float depth = texelFetch(u_camera_depth, pixel, 0).r;
  highp vec4 world = u_window_to_world * vec4(gl_FragCoord.xy, depth, 1.0);
  return world.xyz / world.w;
}

// The normal from its bits (the G-buffer texel's z; the hatching's cache keeps them too).
highp vec3 normal_from_bits(highp uint bits) { return octahedral_decode(unpackSnorm2x16(bits)); }

highp vec3 gbuffer_normal(highp uvec4 texel) { return normal_from_bits(texel.z); }

Surface read_surface(ivec2 pixel) {
  Surface s;
  highp uvec4 texel = texelFetch(u_gbuffer, pixel, 0);
  s.present = gbuffer_present(texel.w);
  s.position_m = surface_position_m(pixel);
  s.light_uv = unpackUnorm2x16(texel.x) * kHatchCoordinatePeriodTiles;
  s.shadow_uv = unpackUnorm2x16(texel.y) * kHatchCoordinatePeriodTiles;
  s.normal = gbuffer_normal(texel);
  s.lod = float(texel.w & 0xFFu) / kLodSteps;
  s.object_id = int(gbuffer_object_id(texel.w));
  s.receives_shadow = (texel.w & 0x10000u) != 0u;
  return s;
}
