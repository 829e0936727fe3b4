// ProjectedGrid: what the water vertex shader needs to place a projected-grid
// vertex (Johanson 2004, "Real-time water rendering: introducing the projected
// grid concept") on the base plane y = h. Filled on the CPU by
// snell::water::to_gpu (water/projected_grid.hpp), which builds it in double
// and stores it relative to `origin` (usually the camera position) so float
// precision is spent near the viewer.
//
// Grid vertex (u, v) in [0,1]^2:
//   A = grid_to_world_ray * vec4(u, v, 0, 1)   // point on the projector's near plane (homogeneous)
//   B = grid_to_world_ray * vec4(u, v, 1, 1)   // point on the projector's far plane  (homogeneous)
//   a = A.xyz / A.w, b = B.xyz / B.w           // both in front of the projector (w > 0)
//   the ray a -> b starts above the plane (the projector is always above it)
//   and hits y = h at t = (a.y - h) / (a.y - b.y) if it descends (a.y > b.y).
// The CPU builds the range so every (u, v) in [0,1]^2 descends; a ray that
// does not (only possible through float error at the horizon) is clamped to a
// far point along the ray (t = plane.w, put on the plane) instead of folding
// behind the projector.
#ifndef SNELL_PROJECTED_GRID_H
#define SNELL_PROJECTED_GRID_H
#include "glsl_cpp.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

struct ProjectedGrid {
  mat4 grid_to_world_ray; // (u,v,0|1,1) -> homogeneous near|far point, coordinates relative to origin.xyz
  vec4 plane;             // x: base height h relative to origin.y (m); y: 1 visible / 0 nothing to draw;
                          // z: minimum descent per unit ray length before clamping (> 0); w: max ray parameter t
  vec4 origin;            // xyz: world position the matrix is relative to (float copy, for reference); w: unused
  ivec4 dims;             // x, y: grid vertex counts along u and v; zw: unused
};

#ifdef __cplusplus
} // namespace snell::gpu
#else
// Position (relative to origin) of grid vertex uv on the base plane y = plane.x.
// `clamped` is true when the ray did not descend and was clamped (should not
// happen inside [0,1]^2; such vertices can be dropped or kept at the far point).
vec3 projected_grid_point(ProjectedGrid g, vec2 uv, out bool clamped) {
  vec4 A = g.grid_to_world_ray * vec4(uv, 0.0, 1.0);
  vec4 B = g.grid_to_world_ray * vec4(uv, 1.0, 1.0);
  vec3 a = A.xyz / A.w;
  vec3 b = B.xyz / B.w;
  float h = g.plane.x;
  float len = length(b - a);
  float descent = a.y - b.y;
  clamped = !(descent > g.plane.z * len);
  float t = clamped ? g.plane.w : min((a.y - h) / descent, g.plane.w);
  vec3 p = a + t * (b - a);
  p.y = h;
  return p;
}
#endif
#endif
