// Phase precision and loop quantisation.
#include "water/amplitudes.hpp"
#include "water/ocean_reference.hpp"
#include "water/phase.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace snell::water;

namespace {
// Reference in x87 long double (64-bit mantissa): omega t mod 2 pi.
double reference_phase(double omega, double t) {
  const long double two_pi = 6.283185307179586476925286766559L;
  long double r = std::fmod(static_cast<long double>(omega) * t, two_pi);
  if (r < 0) r += two_pi;
  if (r >= two_pi / 2) r -= two_pi;
  return static_cast<double>(r);
}
double angle_diff(double a, double b) { return std::remainder(a - b, 2 * M_PI); }
} // namespace

TEST(Phase, ReducedPhaseMatchesLongDouble) {
  static_assert(sizeof(long double) > sizeof(double), "needs extended long double (x86)");
  for (double omega : {0.01, 0.3183, 1.0, 2.718281828, 9.1, 31.4, 140.0})
    for (double t : {0.0, 1e-3, 17.25, 3600.0, 86400.0 * 7, 1e7, 3.3e8}) {
      const double r = reduce_phase(omega, t);
      EXPECT_GE(r, -M_PI);
      EXPECT_LT(r, M_PI);
      EXPECT_NEAR(angle_diff(r, reference_phase(omega, t)), 0.0, 1e-9) << omega << " " << t;
    }
}

// phase_f32 at t = 1e7 s within 1e-6 rad of the double phase (float rounding
// of an angle in [-pi, pi) is <= 1.2e-7).
TEST(Phase, Float32AtLargeTime) {
  for (double omega = 0.05; omega < 40.0; omega *= 1.37) {
    const double t = 1e7;
    EXPECT_NEAR(angle_diff(phase_f32(omega, t), reference_phase(omega, t)), 0.0, 1e-6) << omega;
    // The naive float product would be off by radians: show the test can fail.
    const float naive = std::fmod(static_cast<float>(omega) * static_cast<float>(t), 6.2831853f);
    if (omega > 1.0) {
      EXPECT_GT(std::abs(angle_diff(naive, reference_phase(omega, t))), 1e-4);
    }
  }
}

TEST(Phase, QuantiseOmega) {
  const double T = 120.0, w0 = 2 * M_PI / T;
  for (double w : {0.01, 0.5, 1.234, 7.0}) {
    const double q = quantise_omega(w, T);
    EXPECT_LE(q, w);
    EXPECT_GT(q, w - w0);
    EXPECT_NEAR(q / w0, std::round(q / w0), 1e-9);
  }
  EXPECT_EQ(quantise_omega(1.234, 0.0), 1.234);
}

namespace {
double max_rel_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, m = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i])), m = std::max(m, std::abs(a[i]));
  return d / m;
}
} // namespace

// Quantised omega: the field at t + T equals the field at t, and the field at
// t = 1e7 s equals the field at fmod(1e7, T).
TEST(Phase, LoopedFieldRepeats) {
  OceanParams p;
  p.resolution = 32;
  p.patch_m = 200.0;
  p.loop_period_s = 37.5;
  const OceanSpectrumGridD g = build_spectrum_grid_double(p);
  const double T = p.loop_period_s;
  for (double t : {0.0, 3.1, 20.0}) {
    const OceanFields a = evaluate_ocean(g, t, 1.0), b = evaluate_ocean(g, t + T, 1.0);
    EXPECT_LT(max_rel_diff(a.height, b.height), 1e-6);
    EXPECT_LT(max_rel_diff(a.dx, b.dx), 1e-6);
  }
  EXPECT_EQ(wrap_time(1e7, T), std::fmod(1e7, T));
  EXPECT_NEAR(wrap_time(-1.0, T), T - 1.0, 1e-12);
  const OceanFields far = evaluate_ocean(g, 1e7, 1.0), near = evaluate_ocean(g, wrap_time(1e7, T), 1.0);
  EXPECT_LT(max_rel_diff(far.height, near.height), 1e-6);
  EXPECT_LT(max_rel_diff(far.dz, near.dz), 1e-6);
  // Without quantisation the field does not repeat (the test can fail).
  p.loop_period_s = 0.0;
  const OceanSpectrumGridD u = build_spectrum_grid_double(p);
  EXPECT_GT(max_rel_diff(evaluate_ocean(u, 0.0, 1.0).height, evaluate_ocean(u, T, 1.0).height), 1e-2);
}
