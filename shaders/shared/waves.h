// Wave: one component of the sum-of-sines / Gerstner surface (std430 SSBO).
// H(x,z,t) = sum_i A_i sin(dot(D_i, (x,z)) * w_i + phase_i), phase_i reduced
// mod 2*pi in double on the CPU each frame (water/phase), so huge times stay exact.
#ifndef SNELL_WAVES_H
#define SNELL_WAVES_H
#include "glsl_cpp.h"

#ifdef __cplusplus
namespace snell::gpu {
#endif

#define SNELL_MAX_WAVES 64

struct Wave {
  vec4 dir_k;    // xy: unit direction D (x, z); z: wavenumber w = 2*pi/wavelength (rad/m); w: amplitude A (m)
  vec4 phase;    // x: phase at this frame (rad, in [0, 2*pi)); y: Gerstner Q; zw: unused
};

struct WaveSet {
  ivec4 count;   // x: number of waves, y: model (0 sines, 1 gerstner)
  Wave waves[SNELL_MAX_WAVES];
};

#ifdef __cplusplus
}
#endif
#endif
