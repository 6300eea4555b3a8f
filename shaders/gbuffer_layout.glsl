// The camera G-buffer, one RGBA32UI texel per pixel (written by gbuffer.frag):
//   x: light-hatch coordinates / 16, fract, unorm16 x2   y: shadow-hatch coordinates, same
//   z: world normal, octahedral, snorm16 x2          w: lod (u8, 1/32 steps) | object id << 8
//                                                      | receives shadow << 16 | present << 17
// World position comes from the depth texture and the inverse view-projection.
const highp float kLodSteps = 32.0;
// Hatch coordinates (in tiles of the tonal art map) are kept modulo this many tiles, not one:
// tam_ink.glsl shows each tile of a 16 x 16 block at an offset of its own, so it needs the
// tile's index. 65536 / 16 = 4096 steps a tile: 4 a texel of the map's finest level (1024
// texels), which is shown only where a texel is a pixel or more, so a step is a quarter pixel
// until a texel covers 4 px; 8 a texel a level down, and so on.
const highp float kHatchCoordinatePeriodTiles = 16.0;

// The fields of the flags word w.
bool gbuffer_present(highp uint w) { return (w & 0x20000u) != 0u; }
highp uint gbuffer_object_id(highp uint w) { return (w >> 8) & 0xFFu; }

highp vec2 octahedral_encode(highp vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  highp vec2 folded = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return n.z >= 0.0 ? n.xy : folded;
}

// The inverse of octahedral_encode without a branch (Stubbe's form: the lower hemisphere's
// fold is n.xy -= sign(n.xy) * max(-n.z, 0), the same mapping in fewer operations).
highp vec3 octahedral_decode(highp vec2 e) {
  highp vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  highp float fold = max(-n.z, 0.0);
  n.xy += mix(vec2(fold), vec2(-fold), greaterThanEqual(n.xy, vec2(0.0)));
  return normalize(n);
}
