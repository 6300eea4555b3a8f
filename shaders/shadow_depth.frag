#version 300 es
// Depth only: nothing to write but the depth the rasteriser already has.
precision mediump float;

void main() {}
