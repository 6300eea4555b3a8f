// Ink from the tonal art map and its colour: shared by the hatching and the environment's
// backdrop.
uniform mediump sampler2DArray u_tam;  // layer 0: tones 0,1,2,3; layer 1: tones 3,4,5, paper
uniform mediump sampler2D u_ink_ramp;

// The map is one toroidal tile; laid down as it is, its repeat shows (an autocorrelation of
// about 1 at the tile's period: a brick pattern where strokes cross). So the plane of hatch
// coordinates is cut into cells one tile long along the strokes (u) and one tile high (v),
// each showing the tile at an offset of its own (a hash of the cell): rows of cells whose
// borders across the strokes are moved by a hash of the row, and again by a hash of each of
// kTamBorderSteps strips of the row, up to kTamBorderJitter tiles either way. So a border is
// no straight seam but stroke ends scattered over half a tile, as a hand stops its lines, and
// no border runs on from one row to the next. A cell is still exactly one tile long in every
// strip, so nothing repeats inside it.
// Borders across the strokes are blended over kTamSeamHalfBand tiles each side (an edge a
// few pixels soft, not a cut that aliases), and never less than kTamSeamHalfBandTexels texels
// of the level shown (where a level's texel covers several pixels - a surface seen edge-on,
// its level picked by the larger derivative - a narrower band is a hard edge in a blurred
// picture); the width follows the lod smoothly and the seam stays put. The two samples are
// the same tone of a nested map, so the blend keeps the mean ink. Borders along the strokes (constant v) are a hard
// cut: a stroke cut there is cut lengthwise, which reads as a thinner stroke, not a seam.
// Cost: a second fetch a call in the seams' bands (hatching.frag: up to four a pixel, both
// layers, against two) and three hashes. The second fetch is behind a branch: on a GPU the
// bands are a few per cent of the pixels, coherent, so most warps skip it; llvmpipe runs both
// sides (measured the same as branch free). Default exhibit 1280x720 on llvmpipe, hatching
// pass median 19.1 ms before, 27.5 ms after (render --pass-timing, alternating runs). Blending
// the v borders as well would be four fetches a call; the cut is cheaper.
// Cells repeat every 16 tiles both ways (the G-buffer keeps fract(uv / 16),
// kHatchCoordinatePeriodTiles in gbuffer_layout.glsl), a repeat wider than the screen.
const highp float kTamSeamHalfBand = 0.015;      // tiles, or ...
const highp float kTamSeamHalfBandTexels = 1.5;  // ... texels of the level shown, if wider
const highp float kTamBorderJitter = 0.25;       // tiles, either way
const highp float kTamBorderSteps = 48.0;        // strips of a row, each with its own border
const highp int kTamCellMask = 15;               // cells repeat every kTamCellMask + 1 tiles

// lowbias32 (Wellons): a well-mixed 32-bit hash.
highp uint tam_hash(highp uint x) {
  x ^= x >> 16;
  x *= 0x7FEB352Du;
  x ^= x >> 15;
  x *= 0x846CA68Bu;
  x ^= x >> 16;
  return x;
}

highp vec2 tam_hash_unit2(highp uint h) {
  return vec2(float(h & 0xFFFFu), float(h >> 16)) * (1.0 / 65536.0);
}

// The tile's offset in cell (column, row), in tiles.
highp vec2 tam_cell_offset(highp float column, highp float row) {
  highp uvec2 cell = uvec2(ivec2(column, row) & kTamCellMask);
  return tam_hash_unit2(tam_hash(cell.x | (cell.y << 8) | 0x10000u));
}

// Where the row's borders across the strokes are at v (tiles, from u = 0): the row's stagger
// and the strip's jitter.
highp float tam_border_shift(highp float row, highp float v) {
  highp uint strip = uint(floor(fract(v) * kTamBorderSteps));
  highp vec2 h = tam_hash_unit2(tam_hash(uint(int(row) & kTamCellMask) | (strip << 8)));
  return h.x + (2.0 * h.y - 1.0) * kTamBorderJitter;
}

// The tonal art map's layer texel at hatch coordinates uv (in tiles, any range): the cells'
// samples blended across their seams.
vec4 tam_texel(highp vec2 uv, float layer, float lod) {
  highp float row = floor(uv.y);
  highp float along = uv.x - tam_border_shift(row, uv.y);
  highp float column = floor(along);
  highp float in_cell = along - column;
  // The nearer border's neighbour: weight 1/2 at the border, 0 half_band from it.
  highp float side = in_cell < 0.5 ? -1.0 : 1.0;
  highp float level_texel_tiles = exp2(lod) / float(textureSize(u_tam, 0).x);
  highp float half_band =
      min(max(kTamSeamHalfBand, kTamSeamHalfBandTexels * level_texel_tiles), 0.25);
  float neighbour_weight =
      0.5 * clamp(1.0 - min(in_cell, 1.0 - in_cell) / half_band, 0.0, 1.0);
  vec4 texel = textureLod(u_tam, vec3(uv + tam_cell_offset(column, row), layer), lod);
  if (neighbour_weight > 0.0) {
    vec4 neighbour = textureLod(u_tam, vec3(uv + tam_cell_offset(column + side, row), layer), lod);
    texel = mix(texel, neighbour, neighbour_weight);
  }
  return texel;
}

// A layer texel as hatch_ink_cache.frag keeps it, unorm8 x4 (GLSL ES 3.00 has no
// packUnorm4x8), and back.
highp uint tam_pack_texel(vec4 texel) {
  highp uvec4 bytes = uvec4(clamp(texel, 0.0, 1.0) * 255.0 + 0.5);
  return bytes.x | (bytes.y << 8) | (bytes.z << 16) | (bytes.w << 24);
}

vec4 tam_unpack_texel(highp uint bits) {
  return vec4((uvec4(bits) >> uvec4(0u, 8u, 16u, 24u)) & 0xFFu) * (1.0 / 255.0);
}

// The tonal art map's blend at tone t (tonal_art_map.h: hat weights on the knots 0..6,
// knot 6 = paper): the layer holding the two knots around t, and the weights of that layer's
// four tones. No branch (llvmpipe would run both sides).
struct TamToneWeights {
  float layer;
  vec4 weights;
};

TamToneWeights tam_tone_weights(float t) {
  float s = clamp(t, 0.0, 1.0) * 6.0;
  float layer = s >= 3.0 ? 1.0 : 0.0;
  return TamToneWeights(layer, max(1.0 - abs(s - 3.0 * layer - vec4(0.0, 1.0, 2.0, 3.0)), 0.0));
}

// The blend at tone t from the map at hatch coordinates uv.
float tam_ink(highp vec2 uv, float lod, float t) {
  TamToneWeights blend = tam_tone_weights(t);
  // Rounded to unorm8 as hatch_ink_cache.frag keeps it, so a frame drawn from the map and one
  // drawn from the cache are the same picture to the bit.
  return dot(tam_unpack_texel(tam_pack_texel(tam_texel(uv, blend.layer, lod))), blend.weights);
}

// The same blend from the two layers' texels as tam_pack_texel packs them (the hatching's
// cache, ink_cache_layout.glsl).
float tam_ink_from_layers(highp uint layer0, highp uint layer1, float t) {
  TamToneWeights blend = tam_tone_weights(t);
  return dot(tam_unpack_texel(blend.layer == 1.0 ? layer1 : layer0), blend.weights);
}

// Ink coverage -> sRGB-encoded colour, from a 256-entry ramp made on the CPU.
vec4 inked_colour(float ink) {
  return textureLod(u_ink_ramp, vec2(ink * (255.0 / 256.0) + 0.5 / 256.0, 0.5), 0.0);
}
