// GPU FFT ocean (render::Ocean) against the double-precision CPU reference
// (water/ocean_reference.hpp), the Pierson-Moskowitz calibration (Stewart,
// Introduction to Physical Oceanography, section 16: U10 = 10 m/s -> Hs ~ 2.25 m),
// Jacobian identities, loop time and extreme parameters.
#include "engine/render/ocean_cascades.hpp"
#include "tests/ocean/ocean_test_util.hpp"
#include "tests/support/vulkan_fixture.hpp"
#include "water/amplitudes.hpp"
#include "water/dispersion.hpp"
#include "water/hs.hpp"
#include "water/ocean_reference.hpp"

#include <gtest/gtest.h>

namespace snell::test {
namespace {

using render::Ocean;
using render::plan_cascades;

water::OceanParams base_params(int n = 64, double patch = 200.0) {
  water::OceanParams p;
  p.spectrum = water::SpectrumKind::Jonswap;
  p.wind_speed = 10.0;
  p.wind_direction_deg = 30.0;
  p.patch_m = patch;
  p.resolution = n;
  p.choppiness = 1.0;
  p.seed = 3;
  return p;
}

class OceanGpu : public VulkanTest {
protected:
  render::OceanSurface surface(const Ocean& o, double t) { return render::read_ocean_surface(ctx(), executor_, o, t); }
  render::Executor executor_{ctx()};
};

// Tolerance: relative RMS <= 1e-6 (float FFT and float h0 vs double reference;
// measured 1.0-1.7e-7 for h, dx, dz at N = 32..64); for J, whose error is
// normalised by RMS(J - 1), 2e-6 (measured 5.4e-7); normals 1e-6 absolute
// (measured 1.6e-7).
constexpr double kRelRms = 1e-6;

void expect_matches_reference(const render::OceanSurface& s, const water::OceanFields& ref) {
  EXPECT_LE(relative_rms(s.height, ref.height), kRelRms);
  EXPECT_LE(relative_rms(s.dx, ref.dx), kRelRms);
  EXPECT_LE(relative_rms(s.dz, ref.dz), kRelRms);
  EXPECT_LE(relative_rms(s.jacobian, ref.jacobian, 1.0), 2 * kRelRms);
  double nerr = 0;
  for (size_t i = 0; i < ref.normal.size(); ++i)
    nerr = std::max({nerr, std::fabs(s.nx[i] - ref.normal[i].x), std::fabs(s.ny[i] - ref.normal[i].y),
                     std::fabs(s.nz[i] - ref.normal[i].z)});
  EXPECT_LE(nerr, kRelRms);
  std::printf("rel RMS h %.2e dx %.2e dz %.2e J %.2e, max normal err %.2e\n", relative_rms(s.height, ref.height),
              relative_rms(s.dx, ref.dx), relative_rms(s.dz, ref.dz), relative_rms(s.jacobian, ref.jacobian, 1.0),
              nerr);
}

TEST_F(OceanGpu, MatchesDoubleReference) {
  Ocean o(ctx(), executor_, base_params(64, 200.0), "test");
  for (double t : {0.0, 37.25}) {
    auto s = surface(o, t);
    auto ref = water::evaluate_ocean(o.reference_grid(), t, 1.0);
    ASSERT_GT(max_abs(s.height), 0.05);  // a real sea, not a flat one
    expect_matches_reference(s, ref);
  }
}

TEST_F(OceanGpu, MatchesReferenceAtLargeTime) {
  auto p = base_params(32, 100.0);
  Ocean o(ctx(), executor_, p, "test");
  const double t = 1e7 + 0.375;
  expect_matches_reference(surface(o, t), water::evaluate_ocean(o.reference_grid(), t, 1.0));
}

TEST_F(OceanGpu, PiersonMoskowitzHs) {
  // U10 = 10 m/s (U19.5 = 10.26 m/s): Hs = 0.21 U19.5^2 / g = 2.25 m (Stewart 16.3).
  auto p = base_params(256, 2000.0);
  p.spectrum = water::SpectrumKind::PiersonMoskowitz;
  p.wind_direction_deg = 0.0;
  const water::Spectrum spec(water::spectrum_params(p));
  const double full = water::hs(spec), band = water::band_hs(spec, p.patch_m, p.resolution);
  EXPECT_NEAR(full, 2.25, 0.02 * 2.25);
  // Sampling tolerance: 4 standard errors of the mean of 4 seeds' Hs.
  const int seeds = 4;
  const double tol = 4.0 * water::hs_sampling_rel_sd(p) / std::sqrt(double(seeds));
  ASSERT_LT(tol, 0.05) << "the sampling tolerance would make a weak test";
  double sum = 0;
  for (uint64_t seed = 1; seed <= uint64_t(seeds); ++seed) {
    p.seed = seed;
    Ocean o(ctx(), executor_, p, "test");
    const double t = 10.0 * double(seed);
    auto s = surface(o, t);
    // The GPU field is this seed's draws (Parseval in double), to float FFT precision.
    double ms = 0;
    for (const auto& h : water::evolve_spectrum(o.reference_grid(), t)) ms += std::norm(h);
    EXPECT_NEAR(measured_hs(s.height) / (4.0 * std::sqrt(ms)), 1.0, 1e-5) << "seed " << seed;
    sum += measured_hs(s.height);
  }
  const double measured = sum / seeds;
  std::printf("PM U10=10: full Hs %.4f m, band Hs %.4f m (energy kept %.1f %%), measured %.4f m, tolerance %.2f %%\n",
              full, band, 100.0 * band * band / (full * full), measured, 100 * tol);
  EXPECT_NEAR(measured / band, 1.0, tol);
  // Within the band's stated energy loss of the full-spectrum 2.25 m (plus the sampling tolerance).
  EXPECT_NEAR(measured / 2.25, band / full, tol + 0.02);
}

TEST_F(OceanGpu, NoChoppinessGivesUnitJacobian) {
  // Not bit-exact: dx, dz and the derivatives share complex transforms with
  // real fields (A + iB packing), so float rounding of their Hermitian
  // symmetry leaks ~1e-7 relative into the zero fields.
  auto p = base_params(32, 100.0);
  p.choppiness = 0.0;
  Ocean o(ctx(), executor_, p, "test");
  auto s = surface(o, 5.0);
  const double scale = max_abs(s.height);
  ASSERT_GT(scale, 0.01);
  for (size_t i = 0; i < s.jacobian.size(); ++i) {
    ASSERT_NEAR(s.jacobian[i], 1.0f, 1e-5) << i;
    ASSERT_LE(std::fabs(s.dx[i]), 1e-6 * scale) << i;
    ASSERT_LE(std::fabs(s.dz[i]), 1e-6 * scale) << i;
  }
}

TEST_F(OceanGpu, MeanJacobianIsOne) {
  // mean J - 1 = sum |h~|^2 (kx^2 kz^2 - (kx kz)^2) / k^2 = 0 (Parseval), while J itself varies.
  Ocean o(ctx(), executor_, base_params(64, 200.0), "test");
  auto s = surface(o, 3.0);
  double mean = 0, lo = 1e9;
  for (float j : s.jacobian) mean += j, lo = std::min(lo, double(j));
  mean /= double(s.jacobian.size());
  EXPECT_NEAR(mean, 1.0, 1e-4);
  EXPECT_LT(lo, 0.9);  // the test has teeth: the field is choppy
}

TEST_F(OceanGpu, LoopPeriodRepeatsAndLargeTimeIsClean) {
  auto p = base_params(32, 100.0);
  Ocean o(ctx(), executor_, p, "test");
  const double period = o.loop_period_s();
  ASSERT_GE(period, 200.0);
  auto a = surface(o, 12.5), b = surface(o, 12.5 + period), c = surface(o, 12.5 + 7.0 * period);
  const double scale = max_abs(a.height);
  EXPECT_LE(max_abs_diff(a.height, b.height), 1e-6 * scale);
  EXPECT_LE(max_abs_diff(a.height, c.height), 1e-6 * scale);
  auto big = surface(o, 1e7), wrapped = surface(o, std::fmod(1e7, period));
  EXPECT_LE(max_abs_diff(big.height, wrapped.height), 1e-6 * scale);
  EXPECT_LE(max_abs_diff(big.dx, wrapped.dx), 1e-6 * scale);
  EXPECT_LE(max_abs_diff(big.jacobian, wrapped.jacobian), 1e-6);
  EXPECT_GT(max_abs_diff(a.height, surface(o, 13.5).height), 1e-3 * scale);  // time does move the sea
}

TEST_F(OceanGpu, ExtremeParametersStayFinite) {
  struct Case { double wind, depth, patch; };
  for (auto c : {Case{0.0, 1000.0, 100.0}, Case{60.0, 1000.0, 100.0}, Case{10.0, 0.05, 100.0},
                 Case{10.0, 1000.0, 1.0}, Case{10.0, 1000.0, 1e4}, Case{60.0, 0.05, 1e4}}) {
    auto p = base_params(16, c.patch);
    p.wind_speed = c.wind;
    p.depth_m = c.depth;
    Ocean o(ctx(), executor_, p, "test");
    auto s = surface(o, 1234.5);
    EXPECT_TRUE(all_finite(s)) << "wind " << c.wind << " depth " << c.depth << " patch " << c.patch;
    if (c.wind == 0.0) {
      EXPECT_EQ(max_abs(s.height), 0.0);
    }
  }
}

TEST_F(OceanGpu, WavesTravelDownwindInSceneCompassDirections) {
  // Narrow swell lobe, no choppiness: the sea is rougher along the wind, and
  // dh/dt = -c dh/dx' along the travel direction x', so the height change over
  // a short dt correlates with n.x' (n ~ (-dh/dx, 1, -dh/dz)) positively.
  for (double compass : {90.0, 0.0}) {  // 90 = toward +X, 0 = toward +Z
    scene::Water w;
    w.model = scene::Water::Model::Fft;
    w.wind_direction_deg = compass;
    w.swell = 1.0;
    w.choppiness = 0.0;
    w.patch_m = 200.0;
    w.resolution = 64;
    Ocean o(ctx(), executor_, w, "scene.json");
    auto a = surface(o, 1.0), b = surface(o, 1.05);
    const auto& along = compass == 90.0 ? a.nx : a.nz;
    const auto& across = compass == 90.0 ? a.nz : a.nx;
    double va = 0, vc = 0, corr = 0, dh2 = 0;
    for (size_t i = 0; i < along.size(); ++i) {
      va += along[i] * along[i], vc += across[i] * across[i];
      const double dh = b.height[i] - a.height[i];
      corr += dh * along[i], dh2 += dh * dh;
    }
    EXPECT_GT(va, 4.0 * vc) << compass;
    EXPECT_GT(corr / std::sqrt(dh2 * va), 0.5) << compass;
  }
}

// Cascades carry disjoint, contiguous wavenumber bands, so their variances add
// up to the single patch's over the same band (the spectrum is counted once).
TEST_F(OceanGpu, CascadeBandsPartitionTheSpectrum) {
  water::OceanParams p;
  p.resolution = 32;
  p.patch_m = 400;
  auto plan = plan_cascades(p, 3);
  ASSERT_EQ(plan.size(), 3u);
  for (size_t i = 0; i < plan.size(); ++i) {
    if (i) {
      EXPECT_DOUBLE_EQ(plan[i].band.k_min, plan[i - 1].band.k_max);
      const double ratio = plan[i - 1].params.patch_m / plan[i].params.patch_m;
      EXPECT_GT(std::abs(ratio - std::round(ratio)), 0.3) << "patch sizes must not be multiples of each other";
      // the band starts above this cascade's fundamental, so nothing falls between cascades
      EXPECT_GE(plan[i].band.k_min, 2 * M_PI / plan[i].params.patch_m);
    }
    EXPECT_LT(plan[i].band.k_min, plan[i].band.k_max);
    Ocean o(ctx(), executor_, plan[i].params, "scene.json", plan[i].band);
    const auto& g = o.reference_grid();
    const double dk = 2 * M_PI / g.patch_m;
    for (int iz = 0; iz < g.n; ++iz)
      for (int ix = 0; ix < g.n; ++ix) {
        const double k = dk * std::hypot(double(water::wave_index(ix, g.n)), double(water::wave_index(iz, g.n)));
        if (k < plan[i].band.k_min || k >= plan[i].band.k_max) {
          EXPECT_EQ(std::abs(g.h0[size_t(iz) * g.n + ix]), 0.0) << "cascade " << i << " k " << k;
        }
      }
  }
  // The cascades' energies add up: over each cascade's band (to its own
  // Nyquist pi N / L), the grid's cell variances sum to the spectrum's
  // integral. The grid is a square of cells sampled at their centres, so each
  // cascade carries a discretisation error (here -3.9 %, +4.2 %, +2.4 %) that
  // largely cancels in the sum (-0.7 %). Tolerance 2 %: the smallest cascade
  // carries 7.4 % of the total, so a dropped or double-counted band fails.
  const water::Spectrum spec(water::spectrum_params(p));
  double grid_total = 0, integral_total = 0;
  for (const auto& c : plan) {
    const auto cv = water::cell_variance(c.params);
    const int n = c.params.resolution;
    const double dk = 2 * M_PI / c.params.patch_m, k_nyq = M_PI * n / c.params.patch_m;
    const double k_hi = std::min(c.band.k_max, k_nyq);
    double grid = 0;
    for (int iz = 0; iz < n; ++iz)
      for (int ix = 0; ix < n; ++ix) {
        const double k = dk * std::hypot(double(water::wave_index(ix, n)), double(water::wave_index(iz, n)));
        if (k >= c.band.k_min && k < k_hi) grid += cv[size_t(iz) * n + ix];
      }
    const double integral = water::m0_between(spec, water::dispersion_omega(c.band.k_min, c.params.depth_m),
                                              water::dispersion_omega(k_hi, c.params.depth_m));
    std::printf("cascade L = %.1f m: band [%.4f, %.4f) rad/m, grid m0 %.5e, integral %.5e (%.2f %%)\n",
                c.params.patch_m, c.band.k_min, k_hi, grid, integral, 100.0 * (grid / integral - 1));
    EXPECT_GT(grid, 0.0) << "each cascade carries energy";
    grid_total += grid;
    integral_total += integral;
  }
  EXPECT_NEAR(grid_total / integral_total, 1.0, 0.02);
  EXPECT_THROW(plan_cascades(p, 5), Error);
}

TEST_F(OceanGpu, BadResolutionNamesTheField) {
  scene::Water w;
  w.model = scene::Water::Model::Fft;
  w.resolution = 100;
  try {
    Ocean o(ctx(), executor_, w, "scene.json");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput);
    EXPECT_NE(std::string(e.what()).find("water.resolution"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("100"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace snell::test
