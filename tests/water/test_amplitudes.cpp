// Initial amplitudes h0: determinism, symmetry, zero cells, variance
// convention E[sum |h~|^2] = sum S(k) dk^2, Parseval, realness, patch Hs.
#include "water/amplitudes.hpp"
#include "water/dispersion.hpp"
#include "water/hs.hpp"
#include "water/ocean_reference.hpp"
#include "water/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace snell::water;

namespace {

OceanParams small_params() {
  OceanParams p;
  p.spectrum = SpectrumKind::Jonswap;
  p.wind_speed = 8.0;
  p.fetch_km = 50.0;
  p.wind_direction_deg = 30.0;
  p.patch_m = 300.0;
  p.resolution = 64;
  return p;
}

// Sum S(kx,kz) dk^2 computed here directly from S(omega) D (d omega/dk) / k,
// independent of the amplitude code's per-cell path.
double expected_variance(const OceanParams& p) {
  const Spectrum s(spectrum_params(p));
  const SpreadingParams d = spreading_params(p, s);
  const int n = p.resolution;
  const double dk = 2.0 * M_PI / p.patch_m;
  double sum = 0.0;
  for (int a = -n / 2 + 1; a < n / 2; ++a)
    for (int b = -n / 2 + 1; b < n / 2; ++b) {
      if (a == 0 && b == 0) continue;
      const double kx = a * dk, kz = b * dk, k = std::hypot(kx, kz);
      const double w = dispersion_omega(k, p.depth_m);
      const double th = std::atan2(kz, kx) - p.wind_direction_deg * M_PI / 180.0;
      sum += s.omega_density(w) * spreading(d, w, th) * group_speed(k, p.depth_m) / k * dk * dk;
    }
  return sum;
}

double mean_square(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return s / v.size();
}

} // namespace

TEST(Amplitudes, DeterministicPerSeed) {
  OceanParams p = small_params();
  const OceanSpectrumGrid a = build_spectrum_grid(p), b = build_spectrum_grid(p);
  ASSERT_EQ(a.h0.size(), b.h0.size());
  EXPECT_EQ(std::memcmp(a.h0.data(), b.h0.data(), a.h0.size() * sizeof(a.h0[0])), 0);
  EXPECT_EQ(std::memcmp(a.omega.data(), b.omega.data(), a.omega.size() * sizeof(float)), 0);
  p.seed = 2;
  const OceanSpectrumGrid c = build_spectrum_grid(p);
  int differ = 0;
  for (size_t i = 0; i < a.h0.size(); ++i) differ += a.h0[i] != c.h0[i];
  EXPECT_GT(differ, int(a.h0.size()) / 2);
}

// Splitmix64 known-answer (Steele et al.; first outputs for state 0 are
// 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4): the stream is platform-independent.
TEST(Amplitudes, SplitmixKnownAnswer) {
  EXPECT_EQ(splitmix64_mix(0), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(splitmix64_mix(0x9E3779B97F4A7C15ull), 0x6E789E6AA1B965F4ull);
}

TEST(Amplitudes, HermitianAndZeroCells) {
  const OceanParams p = small_params();
  const OceanSpectrumGridD g = build_spectrum_grid_double(p);
  const int n = g.n;
  for (double t : {0.0, 1.7, 1234.5}) {
    const ComplexGrid h = evolve_spectrum(g, t);
    for (int iz = 0; iz < n; ++iz)
      for (int ix = 0; ix < n; ++ix) {
        const auto a = h[iz * n + ix];
        const auto b = h[mirror_index(iz, n) * n + mirror_index(ix, n)];
        EXPECT_NEAR(std::abs(a - std::conj(b)), 0.0, 1e-15 * (1.0 + std::abs(a)));
        if ((ix == 0 && iz == 0) || ix == n / 2 || iz == n / 2) {
          EXPECT_EQ(a, std::complex<double>(0.0));
          EXPECT_EQ(g.h0[iz * n + ix], std::complex<double>(0.0));
        }
      }
  }
  // omega depends on |k| only, and the grid stores dispersion omega.
  const double dk = 2.0 * M_PI / p.patch_m;
  EXPECT_NEAR(g.omega[3 * n + 5], dispersion_omega(dk * std::hypot(5.0, 3.0), p.depth_m), 1e-15);
}

// Variance convention, averaged over seeds. For each pair {k, -k},
// |h~(k)|^2 + |h~(-k)|^2 = 2|z|^2 with z complex Gaussian of variance
// mu = v(k) + v(-k) (v = S dk^2 / 2 each), so the sum over the grid has
// mean sum 2 mu and variance sum 4 mu^2. Tolerance: 4 standard errors.
TEST(Amplitudes, VarianceConventionParsevalRealness) {
  OceanParams p = small_params();
  const double expected = expected_variance(p);
  const std::vector<double> cv = cell_variance(p);
  double cv_sum = 0.0;
  for (double v : cv) cv_sum += v;
  EXPECT_NEAR(cv_sum / expected, 1.0, 1e-12);

  const int n = p.resolution;
  double var_sum = 0.0; // Var of one seed's sum
  for (int iz = 0; iz < n; ++iz)
    for (int ix = 0; ix < n; ++ix) {
      const double mu = 0.5 * (cv[iz * n + ix] + cv[mirror_index(iz, n) * n + mirror_index(ix, n)]);
      var_sum += 0.5 * 4.0 * mu * mu; // each pair visited twice
    }
  // The library's spread of one draw's Hs is half this relative sd of m0.
  EXPECT_NEAR(hs_sampling_rel_sd(p), 0.5 * std::sqrt(var_sum) / expected, 1e-9);
  const int seeds = 24;
  const double tol = 4.0 * std::sqrt(var_sum / seeds) / expected;
  EXPECT_LT(tol, 0.1) << "test would be too weak";

  double mean = 0.0;
  for (int s = 0; s < seeds; ++s) {
    p.seed = 1000 + s;
    const OceanSpectrumGridD g = build_spectrum_grid_double(p);
    const ComplexGrid h = evolve_spectrum(g, 3.0 * s);
    double spec = 0.0;
    for (auto v : h) spec += std::norm(v);
    const OceanFields f = evaluate_ocean(g, 3.0 * s, 1.0);
    const double measured = mean_square(f.height);
    EXPECT_NEAR(measured / spec, 1.0, 1e-10) << "Parseval";
    EXPECT_LT(f.max_imag_ratio, 1e-12) << "inverse transform should be real";
    mean += measured / seeds;
  }
  EXPECT_NEAR(mean / expected, 1.0, tol) << "tolerance " << tol;
}

// Patch Hs vs spectrum Hs. PM, U10 = 10 m/s: wp = 0.855 rad/s, peak
// wavelength 2 pi g / wp^2 = 84 m; L = 1000 m, N = 256 resolves it with
// 12 fundamentals and ~25 samples per wavelength. The band (omega 0.25..2.81
// rad/s) misses ~1 % of m0 (the tail above Nyquist: alpha g^2 / (4 w^4)),
// so band Hs is within 0.6 % of the full Hs. Measured over 4 seeds: within 4
// standard errors of the random amplitudes (hs_sampling_rel_sd / sqrt(4)).
TEST(Amplitudes, PatchHsMatchesBandHs) {
  OceanParams p;
  p.spectrum = SpectrumKind::PiersonMoskowitz;
  p.wind_speed = 10.0;
  p.patch_m = 1000.0;
  p.resolution = 256;
  const Spectrum s(spectrum_params(p));
  const double full = m0(s), band = band_m0(s, p.patch_m, p.resolution);
  const double w_nyq = dispersion_omega(M_PI * 256 / 1000.0, p.depth_m);
  const double tail = kPmAlpha * 9.81 * 9.81 / (4.0 * std::pow(w_nyq, 4)); // closed form, exp ~ 1
  EXPECT_NEAR((full - band) / full, tail / full, 2e-3);
  EXPECT_GT(band / full, 0.98);
  EXPECT_NEAR(band_hs(s, p.patch_m, p.resolution) / hs(s), 1.0, 0.006);
  double var = 0.0;
  for (int seed = 1; seed <= 4; ++seed) {
    p.seed = seed;
    var += mean_square(evaluate_ocean(build_spectrum_grid_double(p), 0.0, 0.0).height) / 4.0;
  }
  const double tol = 4.0 * hs_sampling_rel_sd(p) / 2.0;
  ASSERT_LT(tol, 0.05) << "the sampling tolerance would make a weak test";
  EXPECT_NEAR(hs_from_m0(var) / hs_from_m0(band), 1.0, tol) << "tolerance " << tol;
}

// The float grid is the double grid rounded.
TEST(Amplitudes, FloatGridIsRoundedDouble) {
  const OceanParams p = small_params();
  const OceanSpectrumGridD d = build_spectrum_grid_double(p);
  const OceanSpectrumGrid f = build_spectrum_grid(p);
  for (size_t i = 0; i < d.h0.size(); ++i) {
    EXPECT_EQ(f.h0[i].real(), static_cast<float>(d.h0[i].real()));
    EXPECT_EQ(f.omega[i], static_cast<float>(d.omega[i]));
  }
}
