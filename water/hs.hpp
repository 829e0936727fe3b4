#pragma once
// Spectral moments and significant wave height.
// m0 = integral S(omega) d omega [m^2]; Hs = 4 sqrt(m0) [m].
// Integration: split at the peak w_p; [w1, wp] by composite 8-point
// Gauss-Legendre in omega, [wp, w2] in u = wp/omega (so w2 = inf is finite),
// kM0Panels panels each. Relative accuracy better than 1e-9 for the spectra
// here (checked against PM's closed form in the tests, which also show the
// rule converging at its order as the panels double).
#include "water/spectrum.hpp"

#include <cmath>

namespace snell::water {

// integral_{w1}^{w2} S(omega) d omega [m^2]; w2 may be +infinity. panels:
// of the composite rule on each side of the peak (the refinement tests vary it).
inline constexpr int kM0Panels = 1024;
double m0_between(const Spectrum& s, double omega1, double omega2, int panels = kM0Panels);
// Full spectrum m0 over (0, inf) [m^2].
double m0(const Spectrum& s, int panels = kM0Panels);
inline double hs_from_m0(double m0_m2);
double hs(const Spectrum& s);

// m0 of the band a square N x N patch of side L resolves: |k| between the
// fundamental 2 pi/L and the Nyquist pi N/L, i.e. omega(2 pi/L) .. omega(pi N/L)
// (an annulus; the square grid's corners beyond pi N / L are not counted) [m^2].
double band_m0(const Spectrum& s, double patch_m, int n);
double band_hs(const Spectrum& s, double patch_m, int n);

inline double hs_from_m0(double m0_m2) {
  return m0_m2 > 0.0 ? 4.0 * std::sqrt(m0_m2) : 0.0;
}

} // namespace snell::water
