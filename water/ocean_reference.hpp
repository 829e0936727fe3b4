#pragma once
// Double-precision CPU reference of the FFT ocean at time t (what the GPU
// implementation must match). Fields are sampled at the undisplaced grid
// points x = (ix, iz) L / N, row-major (iz * N + ix).
//   height h            = IFFT(h~)                                  [m]
//   dx, dz              = lambda IFFT(+i k/|k| h~)  (choppy shift)   [m]
//   slope_x, slope_z    = IFFT(i kx h~), IFFT(i kz h~) = dh/dx, dh/dz
//   ddx_dx, ddz_dz, ddx_dz = -IFFT(kx^2/k h~), -IFFT(kz^2/k h~), -IFFT(kx kz/k h~)
//                         (derivatives of the UNSCALED displacement)
// SIGN: Tessendorf (2001) writes D = -i k/|k| h~ with x' = x + lambda D, but
// with his e^{+ik.x} transform that pulls points away from crests (sharp
// troughs, J < 0 in troughs) for lambda > 0. snell uses +i k/|k| h~, which for
// a single mode h = A sin(theta) gives x' = x + lambda A cos(theta) k^, i.e.
// exactly Gerstner (GPU Gems ch.1) with Q = lambda: lambda > 0 sharpens crests.
// (Equivalently: Tessendorf's formula with lambda -> -lambda.)
//   jacobian J = (1 + l ddx_dx)(1 + l ddz_dz) - l^2 ddx_dz^2, l = lambda
//   normal = normalize(Tz x Tx) of the displaced surface, with
//     Tx = (1 + l ddx_dx, slope_x, l ddx_dz), Tz = (l ddx_dz, slope_z, 1 + l ddz_dz).
// Transform convention: water/dft_reference.hpp (e^{+ikx}, no 1/N^2).
#include "water/amplitudes.hpp"
#include "water/dft_reference.hpp"

#include <glm/vec3.hpp>

#include <vector>

namespace snell::water {

// h~(k, t) = h0(k) e^{i w t} + conj(h0(-k)) e^{-i w t}, phases reduced with
// reduce_phase (water/phase.hpp).
ComplexGrid evolve_spectrum(const OceanSpectrumGridD& g, double t);

struct OceanFields {
  int n = 0;
  double patch_m = 0.0;
  double choppiness = 0.0;
  std::vector<double> height, dx, dz, slope_x, slope_z, ddx_dx, ddz_dz, ddx_dz, jacobian;
  std::vector<glm::dvec3> normal;
  double max_imag_ratio = 0.0; // max |Im| / max |Re| over the transforms (realness check)
};

OceanFields evaluate_ocean(const OceanSpectrumGridD& g, double t, double choppiness);

} // namespace snell::water
