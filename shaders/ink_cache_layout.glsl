// The hatching's per-pixel cache (npr/hatch_ink_cache.h), one RGBA32UI texel a surface pixel,
// written by hatch_ink_cache.frag and read by hatching.frag for a still camera:
//   x: the light hatch's knots 0-3 (the map's layer 0 texel, tam_pack_texel)
//   y: the shadow hatch's knots 0-3
//   z: the light hatch's knots 4, 5 (bits 0-15) | the shadow hatch's (bits 16-31)
//   w: the G-buffer's normal bits (octahedral, snorm16 x2), or kInkCacheOutline on an outline
// The map's layer 1 texel (knots 3, 4, 5, paper) is rebuilt from knot 3 of layer 0 (tone 3 is
// in both layers, sampled alike) and a paper channel that is zero, so the same ink comes out,
// and the word freed keeps the normal: the hatching then reads nothing of the G-buffer.
// packSnorm2x16 never writes -32768 (0x8000) in a half, so that marks an outline pixel, whose
// colour is the outline ink whatever its normal.
const highp uint kInkCacheOutline = 0x80008000u;

highp uvec4 ink_cache_pack(highp uint light_layer0, highp uint light_layer1,
                           highp uint shadow_layer0, highp uint shadow_layer1,
                           highp uint normal_bits) {
  return uvec4(light_layer0, shadow_layer0,
               ((light_layer1 >> 8) & 0xFFFFu) | (((shadow_layer1 >> 8) & 0xFFFFu) << 16),
               normal_bits);
}

// The map's layer 1 texel (tam_pack_texel) from a hatch's knots 0-3 and its knots 4, 5.
highp uint ink_cache_layer1(highp uint layer0, highp uint knots_4_5) {
  return (layer0 >> 24) | (knots_4_5 << 8);
}

bool ink_cache_outline(highp uvec4 cached) { return (cached.w & 0xFFFFu) == 0x8000u; }
