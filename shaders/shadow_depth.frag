#version 300 es
// Depth only: nothing to write but the depth the rasteriser already has, except that a
// billboard's transparent texels write none (its shadow has the sprite's shape).
precision highp float;

#include "sprite_alpha.glsl"

in highp vec2 v_hatch_uv;

void main() {
  if (u_sprite != 0 && !sprite_covers(v_hatch_uv)) discard;
}
