#version 460
// Water grid: each vertex of Johanson's projected grid (shared/projected_grid.h)
// placed on the base plane and displaced by the surface images, computed once
// per vertex (the indexed water_surface draw reuses it for every triangle).
#extension GL_GOOGLE_include_directive : require
#include "shared/frame.h"
#include "shared/view.h"
#include "shared/water_grid.h"
layout(local_size_x = 64) in;
layout(std140, binding = 0) uniform Frame { FrameUniforms frame; };
layout(std140, binding = SNELL_VIEW_BINDING) uniform View { ViewUniforms view; };
layout(binding = 1) uniform sampler2D displacement_tex[SNELL_MAX_CASCADES];
layout(std430, binding = 2) writeonly buffer Grid { GridVertex vertices[]; };
#define SNELL_SURFACE_DISPLACEMENT
#include "water_surface.glsl"

void main() {
  ivec2 dims = view.grid.dims.xy;
  int i = int(gl_GlobalInvocationID.x);
  if (i >= dims.x * dims.y) return;
  ivec2 ij = ivec2(i % dims.x, i / dims.x);
  vec2 uv = vec2(ij) / vec2(dims - 1);
  bool clamped;
  vec3 p = projected_grid_point(view.grid, uv, clamped) + view.grid.origin.xyz;
  vertices[i].world = vec4(p + surface_displacement(p.xz), 1.0);
  vertices[i].base = vec4(p.xz, 0.0, 0.0);
}
