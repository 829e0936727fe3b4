#version 460
// ripples_cols: (I - a dx^2 Ly) x = d along each column, one invocation per
// column, then the step's end: h_next = x + 2h - h_prev (ripples_rhs left
// 2h - h_prev), both levels times the sponge's sigma_i sigma_j.
#extension GL_GOOGLE_include_directive : require
#include "ripples.glsl"
layout(local_size_x = 32) in;
layout(std430, binding = 3) buffer StateOut { vec2 state_out[]; };
layout(std430, binding = 4) buffer Rhs { float rhs[]; };

void main() {
  RippleStepGpu st = frame.steps[pc.step];
  int n = st.grid.x, i = int(gl_GlobalInvocationID.x);
  if (i >= n) return;
  float a = st.step.w, prev = 0.0;
  for (int j = 0; j < n; ++j) {
    prev = (rhs[j * n + i] + a * prev) * lines[j].y;
    rhs[j * n + i] = prev;
  }
  float sigma_i = lines[i].z;
  for (int j = n - 1; j >= 0; --j) {
    if (j < n - 1) prev = rhs[j * n + i] - lines[j].x * prev;
    int k = j * n + i;
    float sigma = sigma_i * lines[j].z;
    vec2 s = state_out[k];
    state_out[k] = vec2(s.x + prev, s.y) * sigma;
  }
}
