// GridVertex: one projected-grid vertex after displacement, written once per
// vertex by the water_grid compute pass and read by the water_surface vertex
// shader through an index buffer (std430, 32 bytes).
#ifndef SNELL_WATER_GRID_H
#define SNELL_WATER_GRID_H
#include "glsl_cpp.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

struct GridVertex {
  vec4 world;  // xyz: displaced position (m, relative to the render origin); w: 1
  vec4 base;   // xy: undisplaced (x, z) on the base plane, where the normals are looked up; zw: unused
};

#ifdef __cplusplus
static_assert(sizeof(GridVertex) == 32, "std430 layout of GridVertex");
}
#endif
#endif
