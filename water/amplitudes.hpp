#pragma once
// Initial spectral amplitudes h0(k) and dispersion omega(k) on an N x N grid.
//
// Grid layout (shared with the GPU): row-major, index = iz * N + ix, FFT
// (natural) order: wave index m = ix for ix < N/2, m = ix - N otherwise;
// kx = 2 pi m / L, kz = 2 pi n / L [rad/m], Delta k = 2 pi / L.
// The DC cell and the Nyquist row and column (ix = N/2 or iz = N/2) are zero.
//
// Time evolution (Tessendorf):  h~(k,t) = h0(k) e^{i w t} + conj(h0(-k)) e^{-i w t},
// which is Hermitian (h~(-k) = conj h~(k)) so the height is real:
//   height(x) = sum_k h~(k) e^{i k.x}   (inverse transform, e^{+i}, NO 1/N^2),
// at x = (ix, iz) L / N. The component h0(k) travels toward -k^, so h0(k) is
// drawn from the spectrum at -k (waves travel downwind).
//
// VARIANCE CONVENTION: h0(k) = (xi_r + i xi_i) / 2 * sqrt(S(-k) dk^2), xi ~ N(0,1),
// so E|h0(k)|^2 = S(-k) dk^2 / 2 and, since h0(k) and h0(-k) are independent,
//   E[sum_k |h~(k,t)|^2] = sum_k S(k) dk^2 = E[mean_x height^2],
// with S(kx,kz) = S(omega) D(omega,theta) (d omega/dk) / k [m^4/rad^2].
#include "water/ocean_params.hpp"

#include <complex>
#include <vector>

namespace snell::water {

// Built in double, stored as float: what the GPU uploads. h0 [m], omega [rad/s]
// (already loop-quantised when OceanParams.loop_period_s > 0).
struct OceanSpectrumGrid {
  int n = 0;
  double patch_m = 0.0;
  std::vector<std::complex<float>> h0;
  std::vector<float> omega;
};

// The same in double (the CPU reference's input).
struct OceanSpectrumGridD {
  int n = 0;
  double patch_m = 0.0;
  std::vector<std::complex<double>> h0;
  std::vector<double> omega;
};

// FFT-order wave index of a grid index: i < n/2 ? i : i - n.
inline int wave_index(int i, int n) { return i < n / 2 ? i : i - n; }
// Grid index of -k: (n - i) % n.
inline int mirror_index(int i, int n) { return (n - i) % n; }

// Directional density S(kx,kz) of waves travelling toward +k [m^4/rad^2].
// wind_rad: direction the wind blows toward, from +x toward +z.
double directional_density(const Spectrum& s, const SpreadingParams& d, double wind_rad,
                           double kx, double kz);

// S(k) dk^2 per cell [m^2], at each cell's own k (DC and Nyquist cells zero).
// The sum is the expected height variance of the patch.
std::vector<double> cell_variance(const OceanParams& p);

// How far one draw of the random amplitudes may stray: each pair {k, -k} of a
// grid holds 2|z|^2 with z complex Gaussian of variance mu = (v(k) + v(-k)) / 2
// (v = cell_variance), so the field's m0 has mean sum v and variance
// sum 2 mu^2 over cells; Hs = 4 sqrt(m0) then has relative standard deviation
// 0.5 sd(m0) / m0, returned here (0 for an empty spectrum).
double hs_sampling_rel_sd(const OceanParams& p);

// Validates p (snell::Error BadInput) and builds h0 and omega.
OceanSpectrumGridD build_spectrum_grid_double(const OceanParams& p);
OceanSpectrumGrid build_spectrum_grid(const OceanParams& p);
OceanSpectrumGrid to_float(const OceanSpectrumGridD& g);
OceanSpectrumGridD to_double(const OceanSpectrumGrid& g);

} // namespace snell::water
