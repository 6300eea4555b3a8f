#version 300 es
// Camera G-buffer (layout in gbuffer_layout.glsl). Runs only when the camera, the scene or
// the style changed. Hatch coordinates are stored already rotated per layer and the mip
// level from their screen derivatives here, where the triangle is known, so full-screen
// passes later sample the tonal art map exactly as a forward pass would.
precision highp float;
precision highp int;

#include "gbuffer_layout.glsl"
#include "sprite_alpha.glsl"

in highp vec3 v_world_position;
in mediump vec3 v_world_normal;
in highp vec2 v_hatch_uv;

uniform mat2 u_light_hatch_rotation;
uniform mat2 u_shadow_hatch_rotation;
uniform float u_hatch_density;  // the style's: strokes per unit of the mesh's hatch coordinates
uniform float u_tam_size_texels;
uniform float u_tam_max_lod;
uniform uint u_object_id;
uniform bool u_receives_shadow;
// A mirror's reflection draws nothing behind the mirror (view/frame_view.h); (0, 0, 0, 1) keeps
// everything.
uniform highp vec4 u_clip_plane;
// ... and only where the camera sees the mirror (the camera's G-buffer shows object
// u_mask_object_id there), so every later pass of the reflection shades those pixels alone;
// 0 draws everywhere.
uniform highp uint u_mask_object_id;
uniform highp usampler2D u_mask_gbuffer;

layout(location = 0) out highp uvec4 o_gbuffer;

float isotropic_lod(vec2 uv) {
  vec2 dx = dFdx(uv) * u_tam_size_texels, dy = dFdy(uv) * u_tam_size_texels;
  return clamp(0.5 * log2(max(dot(dx, dx), dot(dy, dy))), 0.0, u_tam_max_lod);
}

void main() {
  if (u_mask_object_id != 0u &&
      gbuffer_object_id(texelFetch(u_mask_gbuffer, ivec2(gl_FragCoord.xy), 0).w) !=
          u_mask_object_id) {
    discard;
  }
  if (u_sprite != 0 && !sprite_covers(v_hatch_uv)) discard;
  if (dot(u_clip_plane, vec4(v_world_position, 1.0)) < 0.0) discard;
  vec3 normal = normalize(v_world_normal);
  if (!gl_FrontFacing) normal = -normal;
  vec2 light_uv = u_light_hatch_rotation * (v_hatch_uv * u_hatch_density);
  vec2 shadow_uv = u_shadow_hatch_rotation * (v_hatch_uv * u_hatch_density);
  uint lod = uint(isotropic_lod(light_uv) * kLodSteps + 0.5);
  o_gbuffer = uvec4(packUnorm2x16(fract(light_uv / kHatchCoordinatePeriodTiles)),
                    packUnorm2x16(fract(shadow_uv / kHatchCoordinatePeriodTiles)),
                    packSnorm2x16(octahedral_encode(normal)),
                    min(lod, 255u) | (u_object_id << 8) | (u_receives_shadow ? 0x10000u : 0u) |
                        0x20000u);
}
