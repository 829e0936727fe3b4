#include "water/amplitudes.hpp"

#include "water/dispersion.hpp"
#include "water/phase.hpp"
#include "water/rng.hpp"
#include "water/spreading.hpp"

#include <cmath>

namespace snell::water {

double directional_density(const Spectrum& s, const SpreadingParams& d, double wind_rad,
                           double kx, double kz) {
  const double k = std::hypot(kx, kz);
  if (s.zero() || !(k > 0.0)) return 0.0;
  const double h = s.params.depth_m;
  const double w = dispersion_omega(k, h);
  const double theta = std::atan2(kz, kx) - wind_rad;
  // S(k) = S(omega) cg; S(kx,kz) = S(k) D / k.
  return s.k_density(k) * spreading(d, w, theta) / k;
}

namespace {

bool is_zero_cell(int ix, int iz, int n) {
  return (ix == 0 && iz == 0) || ix == n / 2 || iz == n / 2;
}

double wind_radians(const OceanParams& p) { return p.wind_direction_deg * kPi / 180.0; }

std::uint64_t cell_counter(int m, int nn) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(m)) << 32) |
         static_cast<std::uint32_t>(nn);
}

} // namespace

std::vector<double> cell_variance(const OceanParams& p) {
  validate(p);
  const int n = p.resolution;
  const Spectrum s(spectrum_params(p));
  const SpreadingParams d = spreading_params(p, s);
  const double dk = kTwoPi / p.patch_m;
  const double wind = wind_radians(p);
  std::vector<double> v(static_cast<size_t>(n) * n, 0.0);
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      if (is_zero_cell(ix, iz, n)) continue;
      const double kx = dk * wave_index(ix, n), kz = dk * wave_index(iz, n);
      v[static_cast<size_t>(iz) * n + ix] = directional_density(s, d, wind, kx, kz) * dk * dk;
    }
  return v;
}

double hs_sampling_rel_sd(const OceanParams& p) {
  const std::vector<double> cv = cell_variance(p);
  const int n = p.resolution;
  double m0 = 0.0, var_m0 = 0.0;
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const double mu = 0.5 * (cv[size_t(iz) * n + ix] + cv[size_t(mirror_index(iz, n)) * n + mirror_index(ix, n)]);
      m0 += cv[size_t(iz) * n + ix];
      var_m0 += 2.0 * mu * mu;
    }
  return m0 > 0.0 ? 0.5 * std::sqrt(var_m0) / m0 : 0.0;
}

OceanSpectrumGridD build_spectrum_grid_double(const OceanParams& p) {
  validate(p);
  const int n = p.resolution;
  const Spectrum s(spectrum_params(p));
  const SpreadingParams d = spreading_params(p, s);
  const double dk = kTwoPi / p.patch_m;
  const double wind = wind_radians(p);
  OceanSpectrumGridD g;
  g.n = n;
  g.patch_m = p.patch_m;
  g.h0.assign(static_cast<size_t>(n) * n, {0.0, 0.0});
  g.omega.assign(static_cast<size_t>(n) * n, 0.0);
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const int m = wave_index(ix, n), nn = wave_index(iz, n);
      const double kx = dk * m, kz = dk * nn;
      const size_t i = static_cast<size_t>(iz) * n + ix;
      g.omega[i] = quantise_omega(dispersion_omega(std::hypot(kx, kz), p.depth_m), p.loop_period_s);
      if (is_zero_cell(ix, iz, n)) continue;
      // h0(k) carries the waves travelling toward -k (see header).
      const double var = directional_density(s, d, wind, -kx, -kz) * dk * dk;
      if (!(var > 0.0)) continue;
      const Gaussian2 xi = gaussian_pair(p.seed, cell_counter(m, nn));
      const double a = 0.5 * std::sqrt(var);
      g.h0[i] = {a * xi.a, a * xi.b};
    }
  return g;
}

OceanSpectrumGrid to_float(const OceanSpectrumGridD& g) {
  OceanSpectrumGrid f;
  f.n = g.n;
  f.patch_m = g.patch_m;
  f.h0.resize(g.h0.size());
  f.omega.resize(g.omega.size());
  for (size_t i = 0; i < g.h0.size(); ++i) {
    f.h0[i] = {static_cast<float>(g.h0[i].real()), static_cast<float>(g.h0[i].imag())};
    f.omega[i] = static_cast<float>(g.omega[i]);
  }
  return f;
}

OceanSpectrumGridD to_double(const OceanSpectrumGrid& f) {
  OceanSpectrumGridD g;
  g.n = f.n;
  g.patch_m = f.patch_m;
  g.h0.resize(f.h0.size());
  g.omega.resize(f.omega.size());
  for (size_t i = 0; i < f.h0.size(); ++i) {
    g.h0[i] = {f.h0[i].real(), f.h0[i].imag()};
    g.omega[i] = f.omega[i];
  }
  return g;
}

OceanSpectrumGrid build_spectrum_grid(const OceanParams& p) {
  return to_float(build_spectrum_grid_double(p));
}

} // namespace snell::water
