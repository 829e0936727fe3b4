#version 460
// ripples_rows: (I - a dx^2 Lx) x = d along each row, in place, one
// invocation per row (the Thomas algorithm with the host's factors).
#extension GL_GOOGLE_include_directive : require
#include "ripples.glsl"
layout(local_size_x = 32) in;
layout(std430, binding = 4) buffer Rhs { float rhs[]; };

void main() {
  RippleStepGpu st = frame.steps[pc.step];
  int n = st.grid.x, j = int(gl_GlobalInvocationID.x);
  if (j >= n) return;
  float a = st.step.w, prev = 0.0;
  int row = j * n;
  for (int i = 0; i < n; ++i) {
    prev = (rhs[row + i] + a * prev) * lines[i].y;
    rhs[row + i] = prev;
  }
  for (int i = n - 2; i >= 0; --i) {
    prev = rhs[row + i] - lines[i].x * prev;
    rhs[row + i] = prev;
  }
}
