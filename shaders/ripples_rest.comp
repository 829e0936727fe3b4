#version 460
// ripples_rest: water at rest under the sources of the frame's first step,
// h = h_prev = eta0 (the dip each resting object holds down), where the
// field starts (engine/render/ripples.hpp): an object is already in the
// water then, and starting from a flat surface would strike it like a drop.
#extension GL_GOOGLE_include_directive : require
#include "ripples.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 3) writeonly buffer StateOut { vec2 state_out[]; };

void main() {
  int n = frame.steps[0].grid.x;
  ivec2 c = ivec2(gl_GlobalInvocationID.xy);
  if (c.x >= n || c.y >= n) return;
  float eta = dip(0, c);
  state_out[c.y * n + c.x] = vec2(eta);
}
