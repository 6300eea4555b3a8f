#version 300 es
// Depth and stencil only (the volume technique's pre-pass and counting pass).
precision mediump float;

#ifdef CLIP_PLANE
in highp float v_clip_distance;
void main() {
  if (v_clip_distance < 0.0) discard;
}
#else
void main() {}
#endif
