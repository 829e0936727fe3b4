#version 460
// ripples_surface: the ripple field as a surface cascade's texels
// (passes/surface_copy_pass.hpp): displacement (0, h, 0, 0) and normal
// (-dh/dx, 1, -dh/dz, J = 1), h clamped to the frame's bound (so the
// projected grid's water volume holds it), slopes by central differences.
#extension GL_GOOGLE_include_directive : require
#include "ripples.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(std430, binding = 2) readonly buffer State { vec2 state[]; };
layout(std430, binding = 5) writeonly buffer Displacement { vec4 displacement_texels[]; };
layout(std430, binding = 6) writeonly buffer Normal { vec4 normal_texels[]; };

int n;
float height(ivec2 c) {
  if (any(lessThan(c, ivec2(0))) || any(greaterThanEqual(c, ivec2(n)))) return 0.0;
  return clamp(state[c.y * n + c.x].x, -frame.surface.x, frame.surface.x);
}

void main() {
  n = frame.steps[0].grid.x;
  ivec2 c = ivec2(gl_GlobalInvocationID.xy);
  if (c.x >= n || c.y >= n) return;
  float hx = (height(c + ivec2(1, 0)) - height(c - ivec2(1, 0))) * frame.surface.y;
  float hz = (height(c + ivec2(0, 1)) - height(c - ivec2(0, 1))) * frame.surface.y;
  int k = c.y * n + c.x;
  displacement_texels[k] = vec4(0.0, height(c), 0.0, 0.0);
  normal_texels[k] = vec4(-hx, 1.0, -hz, 1.0);
}
