#version 460
// ripples_rhs: per cell, the right-hand side of the ADI step (water/ripples.hpp)
//   d = ((c dt/dx)^2 lap5(h - eta0) - gamma dt (h - h_prev)) / beta
// from the state (h, h_prev) read shifted by the grid's move (0 outside),
// h_prev first moved to h - r (h - h_prev) when this step is r times the
// last one (h - h_prev is the velocity times the step), and the partial next
// state (2h - h_prev, h) that ripples_cols completes.
#extension GL_GOOGLE_include_directive : require
#include "ripples.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 2) readonly buffer StateIn { vec2 state_in[]; };
layout(std430, binding = 3) writeonly buffer StateOut { vec2 state_out[]; };
layout(std430, binding = 4) writeonly buffer Rhs { float rhs[]; };

int n;
ivec2 shift;

vec2 state_at(ivec2 c) {
  c += shift;
  if (any(lessThan(c, ivec2(0))) || any(greaterThanEqual(c, ivec2(n)))) return vec2(0.0);
  return state_in[c.y * n + c.x];
}

void main() {
  RippleStepGpu st = frame.steps[pc.step];
  n = st.grid.x;
  shift = st.grid.yz;
  ivec2 c = ivec2(gl_GlobalInvocationID.xy);
  if (c.x >= n || c.y >= n) return;
  vec2 here = state_at(c);
  here.y = here.x - st.history.x * (here.x - here.y);
  float l = state_at(c + ivec2(-1, 0)).x + state_at(c + ivec2(1, 0)).x + state_at(c + ivec2(0, -1)).x +
            state_at(c + ivec2(0, 1)).x - 4.0 * here.x;
  int k = pc.step;
  if (st.grid.w > 0)  // lap5 of eta0 (0 outside, as h)
    l -= (c.x > 0 ? dip(k, c + ivec2(-1, 0)) : 0.0) + (c.x + 1 < n ? dip(k, c + ivec2(1, 0)) : 0.0) +
         (c.y > 0 ? dip(k, c + ivec2(0, -1)) : 0.0) + (c.y + 1 < n ? dip(k, c + ivec2(0, 1)) : 0.0) -
         4.0 * dip(k, c);
  int at = c.y * n + c.x;
  rhs[at] = (st.step.x * l - st.step.y * (here.x - here.y)) * st.step.z;
  state_out[at] = vec2(2.0 * here.x - here.y, here.x);
}
