// Ink from the tonal art map and its colour: shared by the hatching and the environment's
// backdrop.
uniform mediump sampler2DArray u_tam;  // layer 0: tones 0,1,2,3; layer 1: tones 3,4,5, paper
uniform mediump sampler2D u_ink_ramp;

// The tonal art map's blend at tone t (tonal_art_map.h: hat weights on the knots 0..6,
// knot 6 = paper). The two knots around t are in one layer; no branch (llvmpipe would run
// both sides), one fetch.
float tam_ink(vec2 uv, float lod, float t) {
  float s = clamp(t, 0.0, 1.0) * 6.0;
  float layer = s >= 3.0 ? 1.0 : 0.0;
  vec4 weights = max(1.0 - abs(s - 3.0 * layer - vec4(0.0, 1.0, 2.0, 3.0)), 0.0);
  return dot(textureLod(u_tam, vec3(uv, layer), lod), weights);
}

// Ink coverage -> sRGB-encoded colour, from a 256-entry ramp made on the CPU.
vec4 inked_colour(float ink) {
  return textureLod(u_ink_ramp, vec2(ink * (255.0 / 256.0) + 0.5 / 256.0, 0.5), 0.0);
}
