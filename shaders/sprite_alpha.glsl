// Billboard sprite shapes (scene/billboard.h): true where the sprite is opaque, uv in [0,1]^2
// (v up, the foot at v = 0). Drawn from circles and boxes: an alpha test needs no texture.
// u_sprite: 0 not a sprite, 1 tree, 2 figure, 3 card (opaque), 4 picture: a PNG's alpha
// (u_sprite_picture, R8, NEAREST; scene::picture_covers cuts the same texels on the CPU).
uniform int u_sprite;
uniform mediump sampler2D u_sprite_picture;
uniform highp vec2 u_sprite_hatch_per_uv;  // hatch uv / sprite uv

bool in_circle(vec2 uv, vec2 centre, float radius) { return distance(uv, centre) < radius; }
bool in_box(vec2 uv, vec2 low, vec2 high) { return all(greaterThan(uv, low)) && all(lessThan(uv, high)); }

bool sprite_covers(highp vec2 hatch_uv) {
  vec2 uv = hatch_uv / u_sprite_hatch_per_uv;
  if (u_sprite == 1) {
    return in_box(uv, vec2(0.45, 0.0), vec2(0.55, 0.4)) || in_circle(uv, vec2(0.5, 0.74), 0.24) ||
           in_circle(uv, vec2(0.3, 0.52), 0.2) || in_circle(uv, vec2(0.7, 0.52), 0.2) ||
           in_circle(uv, vec2(0.5, 0.46), 0.2);
  }
  if (u_sprite == 4) return textureLod(u_sprite_picture, uv, 0.0).r >= 0.5;
  if (u_sprite == 2) {
    return in_circle(uv, vec2(0.5, 0.88), 0.09) || in_box(uv, vec2(0.33, 0.38), vec2(0.67, 0.77)) ||
           in_box(uv, vec2(0.36, 0.0), vec2(0.47, 0.4)) || in_box(uv, vec2(0.53, 0.0), vec2(0.64, 0.4));
  }
  return true;
}
