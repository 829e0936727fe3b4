// The ripple solver's per-frame constants (water/ripples.hpp; written by
// engine/render/ripples.cpp before each submit, read by shaders/ripples_*.comp
// as one std430 storage buffer). Step k of the frame reads steps[k].
#ifndef SNELL_RIPPLES_H
#define SNELL_RIPPLES_H
#include "glsl_cpp.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

#define SNELL_MAX_RIPPLE_SOURCES 8
#define SNELL_MAX_RIPPLE_STEPS 16

struct RippleStepGpu {
  vec4 step;   // x: (c dt / dx)^2, y: gamma dt, z: 1 / beta, w: a (the tridiagonal's -off-diagonal)
  ivec4 grid;  // x: n, yz: the cells this step's state is read shifted by (the grid moved), w: sources
  vec4 sources[SNELL_MAX_RIPPLE_SOURCES];  // xy: centre in cells from cell (0, 0)'s corner, z: 1 / radius^2 (cells^-2), w: depth (m)
  vec4 history;  // x: this step's dt over the last one's (h_prev is moved to h - x (h - h_prev), keeping h_t); yzw: unused
};

struct RippleFrameGpu {
  RippleStepGpu steps[SNELL_MAX_RIPPLE_STEPS];
  vec4 surface;  // x: the drawn height's bound (m), y: 1 / (2 dx) (1/m), zw: unused
};

#ifdef __cplusplus
static_assert(sizeof(RippleStepGpu) == 11 * 16, "std430 layout of RippleStepGpu");
}
#endif
#endif
