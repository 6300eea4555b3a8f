// A per-pixel rotation of Poisson taps from interleaved gradient noise (Jimenez 2014),
// turning banding into fine noise the hatching hides. Built from t = tan(angle / 2) in
// [-1, 1] rationally — no sin/cos per pixel.
mat2 tap_rotation() {
  float t = 2.0 * fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715)))) - 1.0;
  vec2 cs = vec2(1.0 - t * t, 2.0 * t) / (1.0 + t * t);  // (cos, sin)
  return mat2(cs.x, cs.y, -cs.y, cs.x);
}
