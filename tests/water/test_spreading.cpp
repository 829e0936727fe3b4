// Directional spreading: normalisation (integral D dtheta = 1 to 1e-6 for
// every omega), shape and published exponents.
#include "water/constants.hpp"
#include "water/spreading.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace snell::water;

namespace {
// Tanh-sinh (double-exponential) quadrature on [a, b]: robust to the
// endpoint cusp of cos^{2s}(theta/2) at theta = pi for small s, and dense
// near theta = 0 where the lobes peak. Step 1/64, |t| <= 4: error < 1e-10 here.
template <typename F> double tanh_sinh(F&& f, double a, double b) {
  const double c = 0.5 * (a + b), r = 0.5 * (b - a), h = 1.0 / 64.0;
  double sum = 0.0;
  for (int i = -256; i <= 256; ++i) {
    const double t = i * h, u = 0.5 * M_PI * std::sinh(t);
    const double x = std::tanh(u), w = 0.5 * M_PI * std::cosh(t) / (std::cosh(u) * std::cosh(u));
    sum += w * f(c + r * x);
  }
  return sum * h * r;
}
double integrate(const SpreadingParams& p, double omega) {
  auto f = [&](double th) { return spreading(p, omega, th); };
  return tanh_sinh(f, -kPi, 0.0) + tanh_sinh(f, 0.0, kPi);
}
} // namespace

TEST(Spreading, NormalisedForEveryOmegaModelAndSwell) {
  for (SpreadingKind kind : {SpreadingKind::Cos2s, SpreadingKind::DonelanBanner, SpreadingKind::Cos2})
    for (double u : {0.5, 10.0, 40.0})
      for (double swell : {0.0, 0.3, 1.0})
        for (double r = 0.05; r < 30.0; r *= 1.37) {
          SpreadingParams p;
          p.kind = kind;
          p.omega_p = 0.9;
          p.wind_speed = u;
          p.swell = swell;
          EXPECT_NEAR(integrate(p, r * p.omega_p), 1.0, 1e-6)
              << "kind " << int(kind) << " U " << u << " swell " << swell << " w/wp " << r;
        }
}

// Hasselmann et al. (1980): s = 6.97 (w/wp)^4.06 below the peak,
// 9.77 (w/wp)^mu above, mu = -2.33 - 1.45 (U/cp - 1.17).
TEST(Spreading, HasselmannExponent) {
  const double wp = 0.8, u = 10.0, cp = 9.81 / wp;
  EXPECT_NEAR(hasselmann_s(0.5 * wp, wp, u), 6.97 * std::pow(0.5, 4.06), 1e-12);
  EXPECT_NEAR(hasselmann_s(wp, wp, u), 9.77, 1e-12);
  const double mu = -2.33 - 1.45 * (u / cp - 1.17);
  EXPECT_NEAR(hasselmann_s(2.0 * wp, wp, u), 9.77 * std::pow(2.0, mu), 1e-12);
  // Narrowest at the peak.
  EXPECT_GT(hasselmann_s(wp, wp, u), hasselmann_s(0.9 * wp, wp, u));
  EXPECT_GT(hasselmann_s(wp, wp, u), hasselmann_s(1.1 * wp, wp, u));
}

// cos-2s normaliser from the Beta integral vs a known value: s = 1 gives
// D = cos^2(theta/2)/pi (integral of cos^2(theta/2) over 2 pi is pi).
TEST(Spreading, Cos2sNormaliserKnownValues) {
  EXPECT_NEAR(cos2s_normaliser(1.0), 1.0 / kPi, 1e-14);
  // s = 2: integral cos^4(theta/2) = 3 pi / 4.
  EXPECT_NEAR(cos2s_normaliser(2.0), 4.0 / (3.0 * kPi), 1e-14);
}

// Donelan et al. (1985): beta = 2.61 r^1.3 (r < 0.95), 2.28 r^-1.3 (< 1.6);
// Banner (1990) above. Peak of D at theta = 0; symmetric.
TEST(Spreading, DonelanBannerShape) {
  EXPECT_NEAR(donelan_banner_beta(0.8), 2.61 * std::pow(0.8, 1.3), 1e-12);
  EXPECT_NEAR(donelan_banner_beta(1.2), 2.28 * std::pow(1.2, -1.3), 1e-12);
  EXPECT_NEAR(donelan_banner_beta(3.0), std::pow(10.0, -0.4 + 0.8393 * std::exp(-0.567 * std::log(9.0))),
              1e-12);
  SpreadingParams p;
  p.kind = SpreadingKind::DonelanBanner;
  p.omega_p = 1.0;
  for (double th = 0.1; th < 3.0; th += 0.3) {
    EXPECT_LT(spreading(p, 1.0, th), spreading(p, 1.0, 0.0));
    EXPECT_NEAR(spreading(p, 1.0, th), spreading(p, 1.0, -th), 1e-15);
  }
}

TEST(Spreading, NoPeakIsIsotropicAndFinite) {
  SpreadingParams p;
  p.omega_p = 0.0;
  EXPECT_DOUBLE_EQ(spreading(p, 1.0, 0.3), 1.0 / kTwoPi);
  p.omega_p = 1.0;
  for (SpreadingKind kind : {SpreadingKind::Cos2s, SpreadingKind::DonelanBanner})
    for (double w : {0.0, 1e-12, 1e-3, 1e3, 1e9}) {
      p.kind = kind;
      const double d = spreading(p, w, kPi);
      EXPECT_TRUE(std::isfinite(d) && d >= 0.0) << w;
    }
}

TEST(Spreading, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5 + 4.0 * kPi), 0.5, 1e-12);
}
