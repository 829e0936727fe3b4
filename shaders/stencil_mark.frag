#version 460
// mirror_mask: no colour; the pipeline's stencil marks where the mirror is.
void main() {}
