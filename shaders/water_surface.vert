#version 460
// Water grid: Johanson's projected grid (shared/projected_grid.h) placed on
// the base plane, then displaced by the surface images.
#extension GL_GOOGLE_include_directive : require
#include "shared/frame.h"
layout(std140, binding = 0) uniform Frame { FrameUniforms frame; };
layout(binding = 2) uniform sampler2D displacement_tex[SNELL_MAX_CASCADES];
#define SNELL_SURFACE_DISPLACEMENT
#include "water_surface.glsl"

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec2 base_xz;

void main() {
  ivec2 dims = frame.grid.dims.xy;
  int quad = gl_VertexIndex / 6;
  int corner = gl_VertexIndex % 6;
  const ivec2 offs[6] = ivec2[](ivec2(0, 0), ivec2(1, 0), ivec2(1, 1), ivec2(0, 0), ivec2(1, 1), ivec2(0, 1));
  ivec2 ij = ivec2(quad % (dims.x - 1), quad / (dims.x - 1)) + offs[corner];
  vec2 uv = vec2(ij) / vec2(dims - 1);
  bool clamped;
  vec3 p = projected_grid_point(frame.grid, uv, clamped) + frame.grid.origin.xyz;
  base_xz = p.xz;
  world_pos = p + surface_displacement(p.xz);
  gl_Position = frame.view_proj * vec4(world_pos, 1.0);
}
