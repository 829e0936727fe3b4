#version 460
// Water grid: the displaced projected-grid vertices of the water_grid pass,
// drawn indexed (each vertex computed once, shared by up to six triangles).
#extension GL_GOOGLE_include_directive : require
#include "shared/view.h"
#include "shared/water_grid.h"
layout(std140, binding = SNELL_VIEW_BINDING) uniform View { ViewUniforms view; };
layout(std430, binding = 2) readonly buffer Grid { GridVertex vertices[]; };

layout(location = 0) out vec3 world_pos;
layout(location = 1) out vec2 base_xz;

void main() {
  GridVertex v = vertices[gl_VertexIndex];
  world_pos = v.world.xyz;
  base_xz = v.base.xy;
  gl_Position = view.view_proj * vec4(world_pos, 1.0);
}
