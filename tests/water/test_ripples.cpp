// The ripple solver's scheme on the CPU, in double (water/ripples_reference):
// the references against each other under refinement (the explicit
// leapfrog converges to the exact-in-time solution at second order, as the
// ADI step does), the ADI step's analytic dispersion relation, its energy
// at 10x the explicit limit (conserved, where the leapfrog blows up just
// past it), damping, the sponge, the dip a resting source settles to, and a
// change of step that keeps the velocity.
// The host's Thomas table (water/ripples.cpp) against a direct solve.
#include "water/ripples.hpp"
#include "water/constants.hpp"
#include "water/ripples_reference.hpp"
#include "tests/water/ripple_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace snell::water;

namespace {

RippleParams small(int n = 32, double damping = 0, int sponge = 0) { return snell::test::ripple_grid(n, damping, sponge); }

// A Gaussian drop of amplitude 0.1 m and radius r at (cx, cz) cells.
std::vector<double> drop(const RippleParams& p, double r_m = 1.0, double cx = -1, double cz = -1) {
  if (cx < 0) cx = p.n / 2.0 - 0.5, cz = p.n / 2.0 - 0.5;
  std::vector<double> h(size_t(p.n) * p.n);
  for (int j = 0; j < p.n; ++j)
    for (int i = 0; i < p.n; ++i) {
      const double dx = (i - cx) * p.dx(), dz = (j - cz) * p.dx();
      h[size_t(j) * p.n + i] = 0.1 * std::exp(-(dx * dx + dz * dz) / (r_m * r_m));
    }
  return h;
}

double rms_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return std::sqrt(s / double(a.size()));
}

// RMS error at time T of a scheme started from the exact solution at 0 and -dt.
template <class Step>
double error_at(const RippleParams& p, double dt, double T, Step step) {
  const auto h0 = drop(p);
  const std::vector<double> v0(h0.size(), 0.0);
  RippleField f{h0, reference_exact(p, h0, v0, -dt)};
  const int steps = int(std::lround(T / dt));
  for (int k = 0; k < steps; ++k) step(p, dt, f);
  return rms_diff(f.h, reference_exact(p, h0, v0, steps * dt));
}

} // namespace

TEST(RipplesReference, ExactSolutionStartsAtTheInitialState) {
  const RippleParams p = small();
  const auto h0 = drop(p);
  const std::vector<double> v0(h0.size(), 0.0);
  EXPECT_LT(rms_diff(reference_exact(p, h0, v0, 0.0), h0), 1e-14);
  // Undamped, a mode at rest returns after one period of its own frequency.
  const auto mode = reference_mode(p.n, 3, 7);
  const double period = 2 * kPi / semi_discrete_omega(p, 3, 7);
  EXPECT_LT(rms_diff(reference_exact(p, mode, std::vector<double>(mode.size(), 0.0), period), mode), 1e-12);
}

TEST(RipplesReference, LeapfrogAndAdiConvergeToTheExactSolutionAtSecondOrder) {
  const RippleParams p = small();
  const double limit = explicit_limit_s(p), T = 1.5;
  for (const bool adi : {false, true}) {
    std::vector<double> errors;
    for (const double f : {0.5, 0.25, 0.125})
      errors.push_back(adi ? error_at(p, f * limit, T, [](auto& pp, double dt, RippleField& fl) {
                         reference_adi_step(pp, dt, fl);
                       })
                           : error_at(p, f * limit, T, reference_leapfrog_step));
    for (size_t k = 1; k < errors.size(); ++k) {
      const double order = std::log2(errors[k - 1] / errors[k]);
      EXPECT_NEAR(order, 2.0, 0.25) << (adi ? "ADI" : "leapfrog") << " halving " << k << ": " << errors[k - 1]
                                    << " -> " << errors[k];
    }
  }
}

TEST(RipplesReference, AdiModeFollowsItsAnalyticDispersionAtTenTimesTheExplicitLimit) {
  const RippleParams p = small();
  const double dt = 10 * explicit_limit_s(p);
  for (const auto& [m, l] : {std::pair{1, 1}, std::pair{3, 5}, std::pair{20, 9}, std::pair{32, 32}}) {
    const double w = adi_omega(p, dt, m, l);
    const auto mode = reference_mode(p.n, m, l);
    RippleField f{mode, mode};
    for (auto& v : f.h_prev) v *= std::cos(w * dt);  // the level before: the mode a step earlier
    const int steps = 60;
    for (int k = 0; k < steps; ++k) reference_adi_step(p, dt, f);
    double worst = 0;
    for (size_t k = 0; k < mode.size(); ++k) {
      const double d = std::abs(f.h[k] - std::cos(steps * w * dt) * mode[k]);
      worst = std::isnan(d) ? INFINITY : std::max(worst, d);
    }
    EXPECT_LT(worst, 1e-9) << "mode " << m << "," << l;
    // The step lags the continuum: its frequency is below c |k| and the semi-discrete one.
    EXPECT_LE(w, semi_discrete_omega(p, m, l) * (1 + 1e-12));
    EXPECT_LE(semi_discrete_omega(p, m, l), continuum_omega(p, m, l) * (1 + 1e-12));
  }
  // At small steps the step's frequency approaches the semi-discrete one (error ~ dt^2).
  const double w_fine = adi_omega(p, explicit_limit_s(p) / 64, 3, 5), w_sd = semi_discrete_omega(p, 3, 5);
  EXPECT_NEAR(w_fine / w_sd, 1.0, 1e-4);
}

TEST(RipplesReference, AdiConservesEnergyAtTenTimesTheExplicitLimitWhereLeapfrogBlowsUp) {
  const RippleParams p = small();
  const double limit = explicit_limit_s(p);
  {
    const double dt = 10 * limit;
    RippleField f{drop(p, 0.6), drop(p, 0.6)};
    reference_adi_step(p, dt, f);
    const double e0 = reference_adi_energy(p, dt, f);
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
      reference_adi_step(p, dt, f);
      const double e = reference_adi_energy(p, dt, f);
      worst = std::isfinite(e) ? std::max(worst, std::abs(e / e0 - 1)) : INFINITY;
    }
    EXPECT_LT(worst, 1e-10);
  }
  {
    const double dt = 1.05 * limit;  // just past the explicit limit
    RippleField f{drop(p, 0.6), drop(p, 0.6)};
    double peak = 0;
    for (int k = 0; k < 500; ++k) {
      reference_leapfrog_step(p, dt, f);
      for (double v : f.h) peak = std::max(peak, std::abs(v));
    }
    EXPECT_GT(peak, 1e3) << "the explicit step should be unstable past its limit";
  }
  {
    const double dt = 0.9 * limit;  // and conserve its own energy within it
    RippleField f{drop(p, 0.6), drop(p, 0.6)};
    reference_leapfrog_step(p, dt, f);
    const double e0 = reference_leapfrog_energy(p, dt, f);
    for (int k = 0; k < 300; ++k) reference_leapfrog_step(p, dt, f);
    EXPECT_NEAR(reference_leapfrog_energy(p, dt, f) / e0, 1.0, 1e-10);
  }
}

TEST(RipplesReference, DampingOnlyLowersTheEnergy) {
  const RippleParams p = small(32, 0.5);
  const double dt = 10 * explicit_limit_s(p);
  RippleField f{drop(p), drop(p)};
  reference_adi_step(p, dt, f);
  double e = reference_adi_energy(p, dt, f);
  const double e0 = e;
  for (int k = 0; k < 200; ++k) {
    reference_adi_step(p, dt, f);
    const double next = reference_adi_energy(p, dt, f);
    EXPECT_LE(next, e * (1 + 1e-12)) << "step " << k;
    e = next;
  }
  EXPECT_LT(e / e0, 0.01);
  // Within the explicit limit the step damps as the equation does: the
  // energy of underdamped waves decays as exp(-gamma t). (Far beyond it the
  // shortest waves are damped less: the step maps them near G = -1.)
  const double fine = 0.5 * explicit_limit_s(p), T = 20.0;
  RippleField g{drop(p), drop(p)};
  reference_adi_step(p, fine, g);
  const double g0 = reference_adi_energy(p, fine, g);
  const int steps = int(T / fine);
  for (int k = 0; k < steps; ++k) reference_adi_step(p, fine, g);
  EXPECT_NEAR(std::log(reference_adi_energy(p, fine, g) / g0), -0.5 * steps * fine, 0.5);
}

TEST(RipplesReference, SpongeAbsorbsWhatAWallReflects) {
  for (const int sponge : {0, 12}) {
    const RippleParams p = small(96, 0, sponge);
    const double dt = explicit_limit_s(p);
    RippleField f{drop(p, 0.5), drop(p, 0.5)};
    reference_adi_step(p, dt, f);
    const double e0 = reference_adi_energy(p, dt, f);
    const int steps = int(3 * p.size_m / p.speed_mps / dt);  // the front crosses the grid three times
    for (int k = 0; k < steps; ++k) reference_adi_step(p, dt, f);
    const double left = reference_adi_energy(p, dt, f) / e0;
    if (sponge == 0) EXPECT_GT(left, 0.99) << "a wall keeps the energy";
    else EXPECT_LT(left, 0.02) << "the sponge should absorb the outgoing waves";
  }
}

TEST(RipplesReference, RestingSourceSettlesToItsDip) {
  RippleParams p = small(64, 3.0, 8);
  const glm::dvec2 origin{-8, -8};
  const std::vector<RippleSource> src{{{0.0, 0.0}, 1.2, 0.15}};
  RippleField f{std::vector<double>(size_t(p.n) * p.n, 0.0), std::vector<double>(size_t(p.n) * p.n, 0.0)};
  const double dt = 4 * explicit_limit_s(p);
  for (int k = 0; k < 400; ++k) reference_adi_step(p, dt, f, src, origin);
  // Cells (31, 31) and (32, 32) straddle the centre; the field holds the dip there.
  for (const int c : {31, 32, 26}) {
    const double want = reference_dip(src, origin, p.dx(), c, c), got = f.h[size_t(c) * p.n + c];
    EXPECT_NEAR(got, want, 0.02 * std::abs(reference_dip(src, origin, p.dx(), 31, 31))) << "cell " << c;
  }
}

TEST(RipplesReference, ChangingTheStepKeepsTheVelocity) {
  const RippleParams p = small();
  const double w = semi_discrete_omega(p, 3, 2);
  const auto mode = reference_mode(p.n, 3, 2);
  const double dt1 = explicit_limit_s(p) / 4, dt2 = dt1 / 10;
  double errors[2];
  for (const bool keep : {false, true}) {
    RippleField f{mode, mode};
    for (auto& v : f.h_prev) v *= std::cos(w * dt1);
    for (int k = 0; k < 37; ++k) reference_adi_step(p, dt1, f);
    if (keep) reference_change_step(f, dt1, dt2);
    for (int k = 0; k < 150; ++k) reference_adi_step(p, dt2, f);
    const double t = 37 * dt1 + 150 * dt2;
    double worst = 0;
    for (size_t k = 0; k < mode.size(); ++k) worst = std::max(worst, std::abs(f.h[k] - std::cos(w * t) * mode[k]));
    errors[keep] = worst;
  }
  EXPECT_LT(errors[1], 0.02) << "kept velocity (to first order: h - h_prev is the velocity half a step back)";
  EXPECT_GT(errors[0], 0.3) << "the old levels read with the new step stand for 10x the velocity";
}

TEST(RipplesHost, WaterlineDipOfASphere) {
  // A sphere of radius 0.6 with its centre 0.1 above the level: its waterline
  // radius is sqrt(0.6^2 - 0.1^2), its draft 0.5.
  const auto dip = waterline_dip({2, 0.1, -3}, 0.6, 0.0, 0.5);
  ASSERT_TRUE(dip.has_value());
  EXPECT_EQ(dip->centre, glm::dvec2(2, -3));
  EXPECT_NEAR(dip->radius_m, 0.7 * std::sqrt(0.35), 1e-12);
  EXPECT_NEAR(dip->depth_m, 0.5 * 0.5, 1e-12);
  // Deep in the water the draft is more than the waterline's radius, which caps the dip.
  EXPECT_NEAR(waterline_dip({0, -0.3, 0}, 0.6, 0.0, 1.0)->depth_m, std::sqrt(0.36 - 0.09), 1e-12);
  EXPECT_FALSE(waterline_dip({0, 0.7, 0}, 0.6, 0.0, 1.0).has_value()) << "above the water";
  EXPECT_FALSE(waterline_dip({0, -0.6, 0}, 0.6, 0.0, 1.0).has_value()) << "just under it";
  EXPECT_EQ(ripple_height_bound(0.6, 0.25), 2.0 * 0.25 * 0.6);
  EXPECT_EQ(ripple_height_bound(0.0, 0.25), kMinHeightBound_m);
}

TEST(RipplesHost, LineTableSolvesTheTridiagonal) {
  const RippleParams p = small(48);
  const RippleStep s = ripple_step(p, 7 * explicit_limit_s(p));
  const auto table = ripple_line_table(p, s);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> d(size_t(p.n)), x(size_t(p.n));
  for (auto& v : d) v = u(rng);
  // Forward elimination and back substitution as the shaders do them.
  double prev = 0;
  for (int i = 0; i < p.n; ++i) x[size_t(i)] = prev = (d[size_t(i)] + s.a * prev) * table[size_t(i)].y;
  for (int i = p.n - 2; i >= 0; --i) x[size_t(i)] -= table[size_t(i)].x * x[size_t(i + 1)];
  for (int i = 0; i < p.n; ++i) {
    const double lhs = (1 + 2 * s.a) * x[size_t(i)] - s.a * ((i > 0 ? x[size_t(i - 1)] : 0) + (i + 1 < p.n ? x[size_t(i + 1)] : 0));
    EXPECT_NEAR(lhs, d[size_t(i)], 2e-5) << "row " << i;  // float table
  }
  EXPECT_EQ(table[0].z, 1.0f);  // no sponge here
  RippleParams q = p;
  q.sponge_cells = 6;
  const auto sponged = ripple_line_table(q, s);
  EXPECT_LT(sponged[0].z, sponged[5].z);
  EXPECT_LT(sponged[5].z, 1.0f);
  EXPECT_EQ(sponged[6].z, 1.0f);
  EXPECT_EQ(sponged[size_t(p.n) - 7].z, 1.0f);
}
