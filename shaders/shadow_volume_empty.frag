#version 300 es
// Depth and stencil only (the volume technique's pre-pass and counting pass).
precision mediump float;

void main() {}
