// CPU ocean reference: Jacobian identities, single-mode equality with the
// analytic Gerstner wave (independent code path), downwind propagation.
#include "water/amplitudes.hpp"
#include "water/gerstner.hpp"
#include "water/ocean_reference.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>

using namespace snell::water;

namespace {
OceanParams params() {
  OceanParams p;
  p.wind_speed = 12.0;
  p.fetch_km = 80.0;
  p.wind_direction_deg = -40.0;
  p.patch_m = 250.0;
  p.resolution = 64;
  return p;
}
double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / v.size();
}
} // namespace

// lambda = 0: J = 1 exactly. Any lambda: mean J = 1 (the linear terms have
// zero mean; by Parseval mean(Dxx Dzz) = mean(Dxz^2) since both are
// sum kx^2 kz^2 / k^2 |h~|^2).
TEST(OceanReference, JacobianIdentities) {
  const OceanSpectrumGridD g = build_spectrum_grid_double(params());
  const OceanFields f0 = evaluate_ocean(g, 5.0, 0.0);
  for (double j : f0.jacobian) ASSERT_EQ(j, 1.0);
  for (double lambda : {0.3, 1.0, 2.5}) {
    const OceanFields f = evaluate_ocean(g, 5.0, lambda);
    EXPECT_NEAR(mean(f.jacobian), 1.0, 1e-6) << lambda;
    EXPECT_NEAR(mean(f.dx), 0.0, 1e-12);
    EXPECT_NEAR(mean(f.height), 0.0, 1e-12);
  }
}

// One Fourier mode with h0(k) = i A/2 is a single wave travelling toward
// D = -k^: height A sin(th), displacement lambda A D cos(th), th = -k.x - w t.
// That is exactly gerstner_eval with Q = lambda, w = |k|, phi = -w
// (sines.hpp phase convention), so positions, Jacobian and normals must agree.
TEST(OceanReference, SingleModeEqualsGerstner) {
  const int n = 32;
  const double L = 100.0, lambda = 0.8, A = 0.9, omega = 1.3, t = 7.25;
  OceanSpectrumGridD g;
  g.n = n;
  g.patch_m = L;
  g.h0.assign(n * n, 0.0);
  g.omega.assign(n * n, omega);
  const int mx = 3, mz = -2;
  g.h0[((mz + n) % n) * n + mx] = {0.0, A / 2.0};
  const OceanFields f = evaluate_ocean(g, t, lambda);

  const double kx = 2 * M_PI * mx / L, kz = 2 * M_PI * mz / L, k = std::hypot(kx, kz);
  WaveComponent w;
  w.amplitude_m = A;
  w.wavenumber = k;
  w.direction = {-kx / k, -kz / k};
  w.phase_rate = -omega;
  w.steepness = lambda;
  ASSERT_LT(w.steepness * w.wavenumber * w.amplitude_m, 1.0);
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const int i = iz * n + ix;
      const double x = ix * L / n, z = iz * L / n;
      const GerstnerPoint p = gerstner_eval({w}, x, z, t);
      EXPECT_NEAR(f.height[i], p.position.y, 1e-12);
      EXPECT_NEAR(x + f.dx[i], p.position.x, 1e-12);
      EXPECT_NEAR(z + f.dz[i], p.position.z, 1e-12);
      EXPECT_NEAR(f.jacobian[i], p.jacobian, 1e-12);
      EXPECT_NEAR(glm::length(f.normal[i] - p.normal), 0.0, 1e-12);
    }
}

// Waves travel downwind: for h(x - c w^ t), dh/dt = -c w^.grad h, so the
// correlation of dh/dt with w^.grad h is strongly negative.
TEST(OceanReference, WavesTravelDownwind) {
  for (double dir : {0.0, 75.0, -140.0}) {
    OceanParams p = params();
    p.wind_direction_deg = dir;
    const OceanSpectrumGridD g = build_spectrum_grid_double(p);
    const double t = 10.0, dt = 1e-3;
    const OceanFields a = evaluate_ocean(g, t - dt, 0.0), b = evaluate_ocean(g, t + dt, 0.0),
                      c = evaluate_ocean(g, t, 0.0);
    const double wx = std::cos(dir * M_PI / 180), wz = std::sin(dir * M_PI / 180);
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t i = 0; i < c.height.size(); ++i) {
      const double ht = (b.height[i] - a.height[i]) / (2 * dt);
      const double gw = wx * c.slope_x[i] + wz * c.slope_z[i];
      sxy += ht * gw, sxx += ht * ht, syy += gw * gw;
    }
    EXPECT_LT(sxy / std::sqrt(sxx * syy), -0.5) << dir;
  }
}

// Slopes, displacements and their derivatives against the naive O(N^4) DFT
// of spectra multiplied here by i kx, i kz, i k/|k|, -kx kz/|k|.
TEST(OceanReference, DerivedFieldsMatchNaiveDft) {
  OceanParams p = params();
  p.resolution = 32;
  const OceanSpectrumGridD g = build_spectrum_grid_double(p);
  const double t = 3.0, lambda = 1.3;
  const OceanFields f = evaluate_ocean(g, t, lambda);
  const ComplexGrid h = evolve_spectrum(g, t);
  const int n = g.n;
  const double dk = 2 * M_PI / g.patch_m;
  ComplexGrid sx(n * n), dz(n * n), dxz(n * n);
  const std::complex<double> I(0, 1);
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const double kx = dk * wave_index(ix, n), kz = dk * wave_index(iz, n), k = std::hypot(kx, kz);
      const int i = iz * n + ix;
      sx[i] = I * kx * h[i];
      if (k > 0) dz[i] = I * kz / k * h[i], dxz[i] = -kx * kz / k * h[i];
    }
  const ComplexGrid a = idft2_naive(sx, n), b = idft2_naive(dz, n), c = idft2_naive(dxz, n);
  double ma = 0, mb = 0, mc = 0;
  for (int i = 0; i < n * n; ++i)
    ma = std::max(ma, std::abs(a[i])), mb = std::max(mb, std::abs(b[i])), mc = std::max(mc, std::abs(c[i]));
  for (int i = 0; i < n * n; ++i) {
    EXPECT_NEAR(f.slope_x[i], a[i].real(), 1e-12 * ma);
    EXPECT_NEAR(f.dz[i], lambda * b[i].real(), 1e-12 * lambda * mb);
    EXPECT_NEAR(f.ddx_dz[i], c[i].real(), 1e-12 * mc);
  }
}
