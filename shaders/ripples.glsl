// Shared by the ripple solver's shaders (passes/ripples_pass.hpp): the
// frame's constants and the line table (water/ripples.hpp).
#ifndef SNELL_RIPPLES_GLSL
#define SNELL_RIPPLES_GLSL
#include "shared/ripples.h"

layout(std430, binding = 0) readonly buffer Frame { RippleFrameGpu frame; };
// Per cell index i: x: c'_i, y: 1 / m_i (Thomas), z: the sponge's factor sigma_i.
layout(std430, binding = 1) readonly buffer Lines { vec4 lines[]; };
layout(push_constant) uniform Push { int step; } pc;

// eta0 of step k's sources at cell c (water/ripples.hpp's RippleSource): each
// one's Gaussian dip, cut off beyond 3 radii.
float dip(int k, ivec2 c) {
  vec2 x = vec2(c) + 0.5;
  float eta = 0.0;
  for (int s = 0; s < frame.steps[k].grid.w; ++s) {
    vec4 src = frame.steps[k].sources[s];
    vec2 d = x - src.xy;
    float q = dot(d, d) * src.z;
    if (q < 9.0) eta -= src.w * exp(-q);
  }
  return eta;
}

#endif
